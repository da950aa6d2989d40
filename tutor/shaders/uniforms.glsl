// uniforms.glsl: the fixed-function state, as uniforms.
// Needs: NUM_LIGHTS (>= 1 when LIGHTING), NUM_CLIP_PLANES.
// Light slots are the enabled lights in id order; every value is in eye
// coordinates, and the light x material products that do not vary per vertex
// are folded on the CPU (Mesa's trick), front face at [i], back at [NUM_LIGHTS + i].

// Everything that changes from object to object travels in ONE array, u_object,
// written with one call per object.  Its layout is declared once, in
// tutor/shaders/layout.py (OBJECT_FIELDS): variants.sources puts its declaration
// and one #define per field (u_mvp, u_modelview, u_normal_matrix, u_color, the
// material's and the light x material products...) in front of this file, and
// tutor/render/uniforms.py packs the values by the same table.

#if LIGHTING
uniform vec4 u_model_ambient;   // a_cs

uniform vec4 u_light_position[NUM_LIGHTS];   // positional: (x/w, y/w, z/w, 1); directional: (unit dir, 0)
uniform vec3 u_spot_direction[NUM_LIGHTS];   // normalized
uniform vec3 u_half_vector[NUM_LIGHTS];      // normalize(L + (0, 0, 1)), for directional lights
uniform float u_spot_cos_cutoff[NUM_LIGHTS];
uniform float u_spot_exponent[NUM_LIGHTS];
uniform vec3 u_attenuation[NUM_LIGHTS];      // constant, linear, quadratic
uniform vec4 u_light_ambient[NUM_LIGHTS];    // raw light colors, for color material
uniform vec4 u_light_diffuse[NUM_LIGHTS];
uniform vec4 u_light_specular[NUM_LIGHTS];
#endif

#if NUM_CLIP_PLANES > 0
uniform vec4 u_clip_plane[NUM_CLIP_PLANES];  // eye coordinates
#endif
