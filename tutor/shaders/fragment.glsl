// fragment.glsl: pick the face's color (or, per pixel, light it here), then the color sum.
// Needs: uniforms.glsl, material.glsl, light.glsl, shade.glsl; PER_PIXEL, TWO_SIDE.

#if PER_PIXEL
in vec3 v_p_eye;
in vec3 v_n_eye;
in float v_n_len;
in vec4 v_color;
#else
SHADE in vec4 v_front;
SHADE in vec4 v_front2;
#if TWO_SIDE
SHADE in vec4 v_back;
SHADE in vec4 v_back2;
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
    primary = v_front;
    secondary = v_front2;
#if TWO_SIDE
    if (!gl_FrontFacing) {
        primary = v_back;
        secondary = v_back2;
    }
#endif
#endif
    frag_color = clamp(primary + secondary, 0.0, 1.0);
}
