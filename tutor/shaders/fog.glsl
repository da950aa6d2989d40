// fog.glsl: GL's fog, as Mesa 22.3's fixed-function pipeline draws it (fragment shader only).
// Needs: FOG (0 none, 1 linear, 2 exp, 3 exp2); the vertex shader's v_fog_z.
// The fog coordinate is |z_eye| of each vertex (GL_EYE_PLANE_ABSOLUTE_NV, Mesa's default
// distance: src/mesa/main/ffvertex_prog.c), interpolated across the triangle with perspective
// (smooth even under glShadeModel(GL_FLAT)); the factor f is computed per fragment and clamped
// to 0..1, then color.rgb = f C + (1 - f) C_fog, alpha kept (tests/test_fog.py measures it).

#if FOG
in float v_fog_z;
uniform vec4 u_fog_color;   // GL_FOG_COLOR, clamped to 0..1 as GL clamps it
uniform vec3 u_fog_params;  // GL_FOG_DENSITY; linear fog's s and END * -s, s = -1 / (END - START) (tutor/render/fog.py)

float fog_factor(float z) {
#if FOG == 1
    return clamp(z * u_fog_params.y + u_fog_params.z, 0.0, 1.0);
#elif FOG == 2
    return clamp(exp(-u_fog_params.x * z), 0.0, 1.0);
#else
    float dz = u_fog_params.x * z;
    return clamp(exp(-dz * dz), 0.0, 1.0);
#endif
}

vec4 fogged(vec4 color) {
    return vec4(mix(u_fog_color.rgb, color.rgb, fog_factor(v_fog_z)), color.a);
}
#else
vec4 fogged(vec4 color) {
    return color;
}
#endif
