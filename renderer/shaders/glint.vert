// Vertex stage: transforms to eye and clip space; with per-vertex shade
// models (flat, smooth) it also lights the vertex.
layout(location = 0) in vec3 a_position;  // object space
layout(location = 1) in vec3 a_normal;    // object space

uniform mat4 u_modelview;
uniform mat4 u_mvp;
uniform mat3 u_normal_matrix;  // inverse transpose of the modelview's upper 3x3

#if FLAT
#define SHADE flat
#else
#define SHADE smooth
#endif

#if PER_FRAGMENT
out vec3 v_position_eye;
out vec3 v_normal_eye;
#else
// Primary and secondary colours are interpolated separately and summed per
// fragment, as GL's colour sum stage does (§3.9).
SHADE out vec4 v_front_primary;
SHADE out vec3 v_front_secondary;
#if BACK_VARYINGS
SHADE out vec4 v_back_primary;
SHADE out vec3 v_back_secondary;
#endif
#endif

void main() {
  vec4 position_eye = u_modelview * vec4(a_position, 1.0);
  gl_Position = u_mvp * vec4(a_position, 1.0);
  // GL_NORMALIZE, per vertex: the unit eye-space normal. With phong these
  // unit normals are what is interpolated (and renormalized per fragment),
  // so a vertex normal's length -- a mesh's own, or what a non-uniform
  // scale makes of it -- never weights the interpolation (docs/LIGHTING.md).
  vec3 n = safe_normalize(u_normal_matrix * a_normal);
#if PER_FRAGMENT
  v_position_eye = position_eye.xyz / position_eye.w;
  v_normal_eye = n;
#else
  vec3 position = position_eye.xyz / position_eye.w;
  LitColor front = light_point(position, n, 0);
  v_front_primary = front.primary;
  v_front_secondary = front.secondary;
#if BACK_VARYINGS
  LitColor back = light_point(position, -n, 1);
  v_back_primary = back.primary;
  v_back_secondary = back.secondary;
#endif
#endif
}
