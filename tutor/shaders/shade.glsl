// shade.glsl: one face's lit color (primary, secondary), both clamped as GL clamps them.
// Needs: light.glsl; APPLY_LIGHTS(f, n, p, e, m, primary, secondary), generated per
// program variant (one add_light call per enabled light, its structure as constants);
// LOCAL_VIEWER, SEPARATE_SPECULAR.

#if LIGHTING
vec3 eye_direction(vec3 p) {
#if LOCAL_VIEWER
    return dot(p, p) > 0.0 ? normalize(-p) : vec3(0.0, 0.0, 1.0);
#else
    return vec3(0.0, 0.0, 1.0);
#endif
}

// f: 0 front, 1 back (n already negated for the back face).
void shade_face(int f, vec3 n, vec3 p, vec4 color, out vec4 primary, out vec4 secondary) {
    Face m = face_material(f, color);
    vec3 e = eye_direction(p);
    primary = m.scene_color;
    secondary = vec4(0.0);
    APPLY_LIGHTS(f, n, p, e, m, primary, secondary);
    primary = clamp(vec4(primary.rgb, m.diffuse.a), 0.0, 1.0);   // lit alpha = diffuse alpha
    secondary = clamp(vec4(secondary.rgb, 0.0), 0.0, 1.0);
}
#endif
