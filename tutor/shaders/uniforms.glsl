// uniforms.glsl: the fixed-function state, as uniforms.
// Needs: NUM_LIGHTS (>= 1 when LIGHTING), NUM_CLIP_PLANES.
// Light slots are the enabled lights in id order; every value is in eye
// coordinates, and the light x material products that do not vary per vertex
// are folded on the CPU (Mesa's trick), front face at [i], back at [NUM_LIGHTS + i].

uniform mat4 u_mvp;             // projection * modelview
uniform mat4 u_modelview;
uniform mat3 u_normal_matrix;   // transpose(inverse(upper 3x3 of modelview))
uniform float u_rescale;        // GL_RESCALE_NORMAL factor (1.0 when off)
uniform vec4 u_color;           // glColor (when the mesh has no per-vertex colors)

#if LIGHTING
uniform vec4 u_scene_color[2];  // e_cm + a_cm * a_cs, per face (terms not tracked by color material)
uniform vec4 u_mat_ambient[2];
uniform vec4 u_mat_diffuse[2];
uniform vec4 u_mat_specular[2];
uniform vec4 u_mat_emission[2];
uniform float u_shininess[2];
uniform vec4 u_model_ambient;   // a_cs

uniform vec4 u_light_position[NUM_LIGHTS];   // positional: (x/w, y/w, z/w, 1); directional: (unit dir, 0)
uniform vec3 u_spot_direction[NUM_LIGHTS];   // normalized
uniform vec3 u_half_vector[NUM_LIGHTS];      // normalize(L + (0, 0, 1)), for directional lights
uniform float u_spot_cos_cutoff[NUM_LIGHTS];
uniform float u_spot_exponent[NUM_LIGHTS];
uniform vec3 u_attenuation[NUM_LIGHTS];      // constant, linear, quadratic
uniform vec4 u_ambient_product[2 * NUM_LIGHTS];
uniform vec4 u_diffuse_product[2 * NUM_LIGHTS];
uniform vec4 u_specular_product[2 * NUM_LIGHTS];
uniform vec4 u_light_ambient[NUM_LIGHTS];    // raw light colors, for color material
uniform vec4 u_light_diffuse[NUM_LIGHTS];
uniform vec4 u_light_specular[NUM_LIGHTS];
#endif

#if NUM_CLIP_PLANES > 0
uniform vec4 u_clip_plane[NUM_CLIP_PLANES];  // eye coordinates
#endif
