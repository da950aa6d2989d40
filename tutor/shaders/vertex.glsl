// vertex.glsl: transform, then (per-vertex shading) light both faces.
// Needs: uniforms.glsl, material.glsl, light.glsl, shade.glsl; PER_PIXEL, SHADE,
// TWO_SIDE, VERTEX_COLORS, NORMALIZE, RESCALE_NORMAL, NUM_CLIP_PLANES.

in vec3 in_position;
in vec3 in_normal;
#if VERTEX_COLORS
in vec4 in_color;
#endif

#if PER_PIXEL
out vec3 v_p_eye;
out vec3 v_n_eye;
out float v_n_len;
out vec4 v_color;
#else
SHADE out vec4 v_front;
#if TWO_SIDE
SHADE out vec4 v_back;
#endif
#if SEPARATE_SPECULAR
SHADE out vec4 v_front2;
#if TWO_SIDE
SHADE out vec4 v_back2;
#endif
#endif
#endif

#if NUM_CLIP_PLANES > 0
out float gl_ClipDistance[NUM_CLIP_PLANES];
#endif
#if FOG
out float v_fog_z;  // the fog coordinate, |z_eye| (fog.glsl)
#endif

vec3 eye_normal() {
    vec3 n = u_normal_matrix * in_normal;
#if NORMALIZE
    n = dot(n, n) > 0.0 ? normalize(n) : n;
#elif RESCALE_NORMAL
    n *= u_rescale;
#endif
    return n;
}

void main() {
    vec3 p_eye = (u_modelview * vec4(in_position, 1.0)).xyz;
    vec3 n_eye = eye_normal();
#if VERTEX_COLORS
    vec4 color = in_color;
#else
    vec4 color = u_color;
#endif
    gl_Position = u_mvp * vec4(in_position, 1.0);
#if NUM_CLIP_PLANES > 0
    for (int k = 0; k < NUM_CLIP_PLANES; k++)
        gl_ClipDistance[k] = dot(u_clip_plane[k], vec4(p_eye, 1.0));
#endif
#if FOG
    v_fog_z = abs(p_eye.z);
#endif

#if PER_PIXEL
    v_p_eye = p_eye;
    v_n_eye = n_eye;
    v_n_len = length(n_eye);
    v_color = color;
#elif LIGHTING
    vec4 secondary;
    shade_face(0, n_eye, p_eye, color, v_front, secondary);
#if SEPARATE_SPECULAR
    v_front2 = secondary;
#endif
#if TWO_SIDE
    shade_face(1, -n_eye, p_eye, color, v_back, secondary);
#if SEPARATE_SPECULAR
    v_back2 = secondary;
#endif
#endif
#else
    v_front = clamp(color, 0.0, 1.0);
#endif
}
