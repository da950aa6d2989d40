// material.glsl: one face's material, with color material applied.
// Needs: uniforms.glsl; CM_AMBIENT, CM_DIFFUSE, CM_SPECULAR, CM_EMISSION
// (bit 0: the front face tracks glColor, bit 1: the back face).

struct Face {
    vec4 scene_color;   // e_cm + a_cm * a_cs
    vec4 ambient;       // a_cm
    vec4 diffuse;       // d_cm
    vec4 specular;      // s_cm
    vec4 emission;      // e_cm
    float shininess;
    bool tracks_ambient, tracks_diffuse, tracks_specular;
};

#if LIGHTING
Face face_material(int f, vec4 color) {
    int bit = 1 << f;
    Face m;
    m.ambient = u_mat_ambient(f);
    m.diffuse = u_mat_diffuse(f);
    m.specular = u_mat_specular(f);
    m.shininess = u_shininess(f);
    m.tracks_ambient = (CM_AMBIENT & bit) != 0;
    m.tracks_diffuse = (CM_DIFFUSE & bit) != 0;
    m.tracks_specular = (CM_SPECULAR & bit) != 0;
    vec4 emission = u_mat_emission(f);
    if (m.tracks_ambient) m.ambient = color;
    if (m.tracks_diffuse) m.diffuse = color;
    if (m.tracks_specular) m.specular = color;
    if ((CM_EMISSION & bit) != 0) emission = color;
    bool folded = !m.tracks_ambient && (CM_EMISSION & bit) == 0;
    m.emission = emission;
    m.scene_color = folded ? u_scene_color(f) : emission + m.ambient * u_model_ambient;
    return m;
}
#endif
