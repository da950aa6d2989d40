// fragment.glsl: pick the face's color (or, per pixel, light it here), then the color sum.
// Needs: uniforms.glsl, material.glsl, light.glsl, shade.glsl, fog.glsl; PER_PIXEL, TWO_SIDE.

#if PER_PIXEL
in vec3 v_p_eye;
in vec3 v_n_eye;
in float v_n_len;
in vec4 v_color;
#else
SHADE in vec4 v_front;
#if TWO_SIDE
SHADE in vec4 v_back;
#endif
#if SEPARATE_SPECULAR
SHADE in vec4 v_front2;
#if TWO_SIDE
SHADE in vec4 v_back2;
#endif
#endif
#endif

out vec4 frag_color;

void main() {
    vec4 primary, secondary;
#if PER_PIXEL
    // The interpolated normal keeps the interpolated length of the vertex normals
    // (unit stays unit; GL's too-long or too-short normals stay so).
    vec3 n = dot(v_n_eye, v_n_eye) > 0.0 ? normalize(v_n_eye) * v_n_len : v_n_eye;
#if LIGHTING
#if TWO_SIDE
    if (!gl_FrontFacing)
        shade_face(1, -n, v_p_eye, v_color, primary, secondary);
    else
#endif
        shade_face(0, n, v_p_eye, v_color, primary, secondary);
#else
    primary = clamp(v_color, 0.0, 1.0);
    secondary = vec4(0.0);
#endif
#else
    // Per-vertex: the colors were lit and clamped in the vertex shader.
#if TWO_SIDE
    primary = gl_FrontFacing ? v_front : v_back;
#else
    primary = v_front;
#endif
#if SEPARATE_SPECULAR
#if TWO_SIDE
    secondary = gl_FrontFacing ? v_front2 : v_back2;
#else
    secondary = v_front2;
#endif
#else
    frag_color = fogged(primary);
    return;
#endif
#endif
    frag_color = fogged(clamp(primary + secondary, 0.0, 1.0));  // the color sum, then fog
}
