// Fragment stage: with per-vertex shade models it picks the interpolated (or
// flat) colour for the side facing the viewer; with `phong` it lights the
// fragment from the interpolated eye-space position and the interpolated
// unit vertex normals, renormalized.
#if FLAT
#define SHADE flat
#else
#define SHADE smooth
#endif

#if PER_FRAGMENT
in vec3 v_position_eye;
in vec3 v_normal_eye;
#else
SHADE in vec4 v_front_primary;
SHADE in vec3 v_front_secondary;
#if BACK_VARYINGS
SHADE in vec4 v_back_primary;
SHADE in vec3 v_back_secondary;
#endif
#endif

layout(location = 0) out vec4 o_color;

void main() {
  // Facing by window-space winding (gl_FrontFacing, as glFrontFace sets it
  // per object), as GL decides it (§2.14.1 eq. 2.6), not by the sign of n.v.
  bool back = TWO_SIDE && !gl_FrontFacing;
#if PER_FRAGMENT
  vec3 n = safe_normalize(v_normal_eye);
  o_color = back ? color_sum(light_point(v_position_eye, -n, 1))
                 : color_sum(light_point(v_position_eye, n, 0));
#elif BACK_VARYINGS
  o_color = back ? color_sum(LitColor(v_back_primary, v_back_secondary))
                 : color_sum(LitColor(v_front_primary, v_front_secondary));
#else
  o_color = color_sum(LitColor(v_front_primary, v_front_secondary));
#endif
}
