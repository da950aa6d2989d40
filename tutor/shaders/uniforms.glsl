// uniforms.glsl: the fixed-function state, as uniforms.
// Needs: NUM_LIGHTS (>= 1 when LIGHTING), NUM_CLIP_PLANES, OBJECT_SLOTS.
// Light slots are the enabled lights in id order; every value is in eye
// coordinates, and the light x material products that do not vary per vertex
// are folded on the CPU (Mesa's trick), front face at [i], back at [NUM_LIGHTS + i].

// Everything that changes from object to object travels in ONE array, written
// with one call per object (tutor/render/uniforms.py packs it in this order):
uniform vec4 u_object[OBJECT_SLOTS];
#define u_mvp mat4(u_object[0], u_object[1], u_object[2], u_object[3])          // projection * modelview
#define u_modelview mat4(u_object[4], u_object[5], u_object[6], u_object[7])
#define u_normal_matrix mat3(u_object[8].xyz, u_object[9].xyz, u_object[10].xyz)  // transpose(inverse(3 x 3))
#define u_rescale u_object[11].x       // GL_RESCALE_NORMAL factor (1.0 when off)
#define u_shininess(f) u_object[11][1 + (f)]
#define u_color u_object[12]           // glColor (when the mesh has no per-vertex colors)
#define u_scene_color(f) u_object[13 + (f)]   // e_cm + a_cm * a_cs (terms not tracked by color material)
#define u_mat_ambient(f) u_object[15 + (f)]
#define u_mat_diffuse(f) u_object[17 + (f)]
#define u_mat_specular(f) u_object[19 + (f)]
#define u_mat_emission(f) u_object[21 + (f)]
#define u_ambient_product(j) u_object[23 + (j)]
#define u_diffuse_product(j) u_object[23 + 2 * NUM_LIGHTS + (j)]
#define u_specular_product(j) u_object[23 + 4 * NUM_LIGHTS + (j)]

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
