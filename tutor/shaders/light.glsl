// light.glsl: the fixed-function lighting equation (OpenGL 2.1, 2.14.1) for one face.
// Needs: uniforms.glsl, material.glsl; MAX_SPECULAR_FACTOR, MIN_ATTENUATION_DENOMINATOR
// (tutor.lighting.equation's constants, put here by variants.py); SPECULAR_PHONG (1: the
// lecture's max(R.E, 0)^s instead of GL's max(n.H, 0)^s, a teaching option).
// Matches tutor.lighting.shade: attenuation for positional lights only, the spot
// cone for every light, specular only where n.L > 0, and 0^0 = 1.

#if LIGHTING
// x^y with 0^0 = 1 (GLSL leaves pow(0, 0) undefined).
float pow0(float x, float y) {
    return y == 0.0 ? 1.0 : pow(x, y);
}

// The equation's sums over the lights, kept apart so that a term can be shown alone.
struct Sums {
    vec4 ambient;       // sum att * spot * a_cm * a_cl
    vec4 diffuse;       // sum att * spot * max(n.L, 0) * d_cm * d_cl
    vec4 specular;      // sum att * spot * f * max(n.H, 0)^s * s_cm * s_cl
    float attenuation;  // light slot TERM_LIGHT's distance attenuation
    float spot;         // light slot TERM_LIGHT's spot factor
};

// Adds light slot i's share to the sums.  n_unit: normalize(n), the light's
// direction when it sits exactly at the vertex (see tutor.lighting.equation).
void add_light(int i, int f, bool directional, bool spot, bool attenuated,
               vec3 n, vec3 n_unit, vec3 p, vec3 e, Face m, inout Sums sums) {
    vec3 l;
    float att = 1.0;
    if (directional) {
        l = u_light_position[i].xyz;
    } else {
        vec3 vp = u_light_position[i].xyz - p;
        float d2 = dot(vp, vp);
        float inv_d = inversesqrt(d2);
        l = d2 > 0.0 ? vp * inv_d : n_unit;
        if (attenuated) {
            float d = d2 * inv_d;
            vec3 k = u_attenuation[i];
            att = 1.0 / max(k.x + d * (k.y + k.z * d), MIN_ATTENUATION_DENOMINATOR);
        }
    }
    float spot_factor = 1.0;
    if (spot) {
        float c = dot(-l, u_spot_direction[i]);
        spot_factor = c >= u_spot_cos_cutoff[i] ? pow0(max(c, 0.0), u_spot_exponent[i]) : 0.0;
    }
    if (i == TERM_LIGHT) {
        sums.attenuation = att;
        sums.spot = spot_factor;
    }
    att *= spot_factor;
    int j = f * NUM_LIGHTS + i;
    vec4 ambient = m.tracks_ambient ? m.ambient * u_light_ambient[i] : u_ambient_product(j);
    vec4 diffuse = m.tracks_diffuse ? m.diffuse * u_light_diffuse[i] : u_diffuse_product(j);
    vec4 specular = m.tracks_specular ? m.specular * u_light_specular[i] : u_specular_product(j);
    float n_dot_l = dot(n, l);
#if SPECULAR_PHONG
    float spec_base = 2.0 * n_dot_l * dot(n, e) - dot(l, e);  // R.E, R = 2 (n.L) n - L (the lecture's V.R)
#else
    float n_dot_h;
#if !LOCAL_VIEWER
    if (directional) {
        n_dot_h = dot(n, u_half_vector[i]);  // L and E are both constant: H is too
    } else
#endif
    {
        vec3 h = l + e;
        float h2 = dot(h, h);
        n_dot_h = h2 > 0.0 ? dot(n, h) * inversesqrt(h2) : 0.0;
    }
    float spec_base = n_dot_h;  // GL's Blinn
#endif
    // capped as tutor.lighting caps it: a zero channel times it stays 0
    float spec = n_dot_l > 0.0 ? min(pow0(max(spec_base, 0.0), m.shininess), MAX_SPECULAR_FACTOR) : 0.0;
    sums.ambient += att * ambient;
    sums.diffuse += att * max(n_dot_l, 0.0) * diffuse;
    sums.specular += att * spec * specular;
}
#endif
