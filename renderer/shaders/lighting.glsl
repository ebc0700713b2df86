// OpenGL 2.1 fixed-function lighting, in eye coordinates (GL 2.1 spec §2.14.1,
// equations 2.2-2.5; docs/LIGHTING.md):
//
//   c_pri = e_cm + a_cm*a_cs
//         + sum_i att_i * spot_i * [ a_cm*a_cli + (n.VP_i) d_cm*d_cli + f_i (n.h_i)^s s_cm*s_cli ]
//
// where every dot product is clamped at 0, f_i = (n.VP_i > 0), h_i = VP_i + (0,0,1)
// (infinite viewer) or VP_i + normalize(-V) (local viewer), normalized;
// att_i = 1/(k0 + k1 d + k2 d^2) for positional lights only; spot_i = c^e if
// c >= cos(cutoff) else 0 (1 when cutoff = 180). With separate specular the
// specular part goes to c_sec. Each of c_pri, c_sec is clamped after the sum
// (§2.14.6), and the colour sum (§3.9) adds c_sec to c_pri and clamps again.
//
// As in Mesa (light.c), the products of material and light colours and the
// scene colour e_cm + a_cm*a_cs are formed once per draw on the CPU.
//
// One source, two builds (renderer/programs.cpp writes the prelude):
//   specialized: every feature of the key is a constant (`#define
//     LOCAL_VIEWER false`, `const bool kSpot[2] = bool[](false, true)`,
//     LIGHT_COUNT = NUM_LIGHTS = the enabled lights), so the compiler unrolls
//     the loop and folds every `if (FEATURE)` away: a scene computes only what
//     it needs;
//   uber: the same names are uniforms (`#define LOCAL_VIEWER u_local_viewer`,
//     `#define SPOT(i) u_spot[i]`, LIGHT_COUNT = u_light_count, NUM_LIGHTS = 8
//     slots), every branch live: one program per shade model serves any scene.
// Features, as the key names them:
//   LIGHT_COUNT, POSITIONAL(i), SPOT(i), ATTENUATED(i), HOISTED_HALF(i),
//   LOCAL_VIEWER, TWO_SIDE, SEPARATE_SPECULAR, REFLECTION_TERM, SHININESS_ZERO
// Structural in both builds (they change the interface between the stages):
//   NUM_LIGHTS (array sizes), PER_FRAGMENT, FLAT, BACK_VARYINGS (a back colour
//   is interpolated: two-sided specialized programs, and every uber program).

// No light arrays without lights (GLSL has no zero-sized arrays); the uber
// build always has its 8 slots.
#if NUM_LIGHTS > 0
uniform vec3 u_light_position[NUM_LIGHTS];   // eye space: point (already divided by w) or unit direction
uniform vec3 u_light_attenuation[NUM_LIGHTS];  // k0, k1, k2
uniform vec3 u_spot_direction[NUM_LIGHTS];     // eye space, unit
uniform float u_spot_cos_cutoff[NUM_LIGHTS];
uniform float u_spot_exponent[NUM_LIGHTS];
// A directional light seen by an infinite viewer has a constant half vector,
// h = normalize(VP + (0,0,1)): formed once per frame on the CPU (the seed's
// §4.4, "the computation can be done only once"), in both builds.
uniform vec3 u_half_vector[NUM_LIGHTS];  // unit; used where HOISTED_HALF(i)
// Per side (0 front, 1 back): material x light colour products.
uniform vec3 u_ambient_product[2 * NUM_LIGHTS];
uniform vec3 u_diffuse_product[2 * NUM_LIGHTS];
uniform vec3 u_specular_product[2 * NUM_LIGHTS];
#endif
uniform vec3 u_scene_color[2];  // e_cm + a_cm*a_cs, per side
uniform float u_alpha[2];       // d_cm alpha, per side
uniform float u_shininess[2];

// x^e for x >= 0, with x^0 = 1 everywhere: GLSL leaves pow(0.0, 0.0)
// undefined, GL defines (n.h)^0 = 1 (Mesa's "degenerate" path does the same).
float power(float x, float e) {
  return e == 0.0 ? 1.0 : pow(x, e);
}

// |v| without float32 overflow or underflow: length() squares the
// components, so |v| ~ 1e30 gave Inf and |v| ~ 1e-30 gave 0. Outside
// [1e-18, 1e18] the vector is first divided by its largest component (the
// better-conditioned form); inside, the plain length(), bit for bit as before.
float safe_length(vec3 v) {
  float len = length(v);
  if (len > 1e-18 && len < 1e18) return len;
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  return m > 0.0 ? m * length(v / m) : 0.0;
}

// Unit vector, or zero for a zero-length input (a degenerate normal lights
// nothing instead of turning the pixel into NaN).
vec3 safe_normalize(vec3 v) {
  float len = safe_length(v);
  return len > 0.0 ? v / len : vec3(0.0);
}

#if NUM_LIGHTS > 0
float attenuation(int i, float d) {
  vec3 k = u_light_attenuation[i];
  return 1.0 / (k.x + (k.y + k.z * d) * d);
}

// c = (-VP).s, lit when c >= cos(cutoff) (a hard edge, §2.14.1).
float spot_factor(int i, vec3 light_dir) {
  float c = dot(-light_dir, u_spot_direction[i]);
  return c >= u_spot_cos_cutoff[i] ? power(max(c, 0.0), u_spot_exponent[i]) : 0.0;
}

float specular_term(int i, vec3 n, vec3 light_dir, vec3 view_dir, float shininess) {
  // Shininess 0 on every material of the draw: (n.h)^0 = (r.v)^0 = 1 wherever
  // the gate lets the specular through, with no vector or pow to compute.
  if (SHININESS_ZERO) return 1.0;
  if (REFLECTION_TERM) {
    // The lecture's (r.v)^s, r the reflection of the incoming light about n.
    vec3 r = reflect(-light_dir, n);
    return power(max(dot(r, view_dir), 0.0), shininess);
  }
  vec3 h = HOISTED_HALF(i) ? u_half_vector[i] : safe_normalize(light_dir + view_dir);
  return power(max(dot(n, h), 0.0), shininess);
}
#endif  // NUM_LIGHTS > 0

struct LitColor {
  vec4 primary;
  vec3 secondary;
};

// The whole equation at one point. position: eye space; n: unit eye-space
// normal, already negated for a back face; side: 0 front, 1 back material.
LitColor light_point(vec3 position, vec3 n, int side) {
  vec3 primary = u_scene_color[side];
  vec3 secondary = vec3(0.0);
  vec3 view_dir = LOCAL_VIEWER ? safe_normalize(-position) : vec3(0.0, 0.0, 1.0);
#if NUM_LIGHTS > 0
  for (int i = 0; i < LIGHT_COUNT; ++i) {
    vec3 light_dir = u_light_position[i];
    float factor = 1.0;
    if (POSITIONAL(i)) {
      vec3 to_light = u_light_position[i] - position;
      float d = safe_length(to_light);  // a light at w ~ 1e-30 is ~1e30 away
      // A light exactly on the surface (d = 0) has no direction: light it
      // from the normal, so the diffuse term is full and finite.
      light_dir = d > 0.0 ? to_light / d : n;
      if (ATTENUATED(i)) factor = attenuation(i, d);
    }
    if (SPOT(i)) factor *= spot_factor(i, light_dir);
    int slot = side * NUM_LIGHTS + i;
    float n_dot_l = dot(n, light_dir);
    vec3 lit = u_ambient_product[slot] + max(n_dot_l, 0.0) * u_diffuse_product[slot];
    vec3 specular = n_dot_l > 0.0  // the specular gate f_i
        ? specular_term(i, n, light_dir, view_dir, u_shininess[side]) * u_specular_product[slot]
        : vec3(0.0);
    if (SEPARATE_SPECULAR) {
      primary += factor * lit;
      secondary += factor * specular;
    } else {
      primary += factor * (lit + specular);
    }
  }
#endif
  return LitColor(vec4(clamp(primary, 0.0, 1.0), clamp(u_alpha[side], 0.0, 1.0)),
                  clamp(secondary, 0.0, 1.0));
}

// The colour sum (§3.9): primary + secondary, clamped.
vec4 color_sum(LitColor c) {
  return vec4(clamp(c.primary.rgb + c.secondary, 0.0, 1.0), c.primary.a);
}
