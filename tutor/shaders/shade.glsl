// shade.glsl: one face's lit color (primary, secondary), both clamped as GL clamps them.
// Needs: light.glsl; APPLY_LIGHTS(f, n, n_unit, p, e, m, sums), generated per program variant
// (one add_light call per enabled light, its structure as constants); LOCAL_VIEWER,
// SEPARATE_SPECULAR; TERM (0 the whole equation; 1 emission, 2 ambient, 3 diffuse,
// 4 specular, 5 attenuation, 6 spot factor of light slot TERM_LIGHT, alone).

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
    Sums sums = Sums(vec4(0.0), vec4(0.0), vec4(0.0), 1.0, 1.0);
    vec3 n_unit = dot(n, n) > 0.0 ? normalize(n) : vec3(0.0);
    APPLY_LIGHTS(f, n, n_unit, p, e, m, sums);
    secondary = vec4(0.0);
#if TERM == 0
    primary = m.scene_color + sums.ambient + sums.diffuse;
#if SEPARATE_SPECULAR
    secondary = sums.specular;
#else
    primary += sums.specular;
#endif
    primary.a = m.diffuse.a;  // the lit alpha is the diffuse alpha
#elif TERM == 1
    primary = vec4(m.emission.rgb, 1.0);
#elif TERM == 2
    primary = vec4((m.ambient * u_model_ambient + sums.ambient).rgb, 1.0);
#elif TERM == 3
    primary = vec4(sums.diffuse.rgb, 1.0);
#elif TERM == 4
    primary = vec4(sums.specular.rgb, 1.0);
#elif TERM == 5
    primary = vec4(vec3(sums.attenuation), 1.0);
#else
    primary = vec4(vec3(sums.spot), 1.0);
#endif
    primary = clamp(primary, 0.0, 1.0);
    secondary = clamp(vec4(secondary.rgb, 0.0), 0.0, 1.0);
}
#endif
