// The scene model: a plain, fully-defaulted description of what to render.
//
// This is the neutral form that the parser (api/parse.h) produces from the
// JSON contract in docs/SCENE.md, and that every consumer reads: the GL
// renderer, the CPU evaluation in the tests, the canonical form (ETag), the
// OpenAPI schema and the web page's limits. Defaults are OpenGL 2.1's initial
// fixed-function state (GL 2.1 spec Table 2.10) unless docs/SCENE.md says
// otherwise. No GL, no HTTP here.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace glint {

using Color = glm::dvec4;  // RGBA, unclamped: light colours may exceed 1 or be negative

enum class ShadeModel { flat, smooth, phong };
enum class Projection { perspective, ortho };
enum class ColorControl { single, separate_specular };
enum class SpecularTerm { half_vector, reflection };
enum class ImageFormat { png, png16, exr };
enum class LightSpace { world, eye };
enum class RendererKind { gl, reference };  // glint: "reference" is the exact CPU ray caster
// glint: tessellation as given (fixed) or chosen from the projected size
// (automatic, api/detail.h). An object's `scene` takes the scene's.
enum class Detail { fixed, automatic };
enum class ObjectDetail { scene, fixed, automatic };
// glFrontFace: which window-space winding is a front face.
enum class FrontFace { ccw, cw };

struct Camera {
  glm::dvec3 eye{0, 0, 5};
  glm::dvec3 center{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
  Projection projection = Projection::perspective;
  double fovy_deg = 45;  // perspective only
  double left = -1, right = 1, bottom = -1, top = 1;  // ortho only
  double near_plane = 0.1, far_plane = 100;

  friend bool operator==(const Camera&, const Camera&) = default;
};

struct LightModel {
  Color ambient{0.2, 0.2, 0.2, 1};  // GL_LIGHT_MODEL_AMBIENT
  bool local_viewer = false;        // GL_LIGHT_MODEL_LOCAL_VIEWER
  bool two_side = false;            // GL_LIGHT_MODEL_TWO_SIDE
  ColorControl color_control = ColorControl::single;
  SpecularTerm specular_term = SpecularTerm::half_vector;

  friend bool operator==(const LightModel&, const LightModel&) = default;
};

struct Light {
  bool enabled = true;
  glm::dvec4 position{0, 0, 1, 0};  // homogeneous: w == 0 is directional
  LightSpace space = LightSpace::world;
  Color ambient{0, 0, 0, 1};
  Color diffuse{0, 0, 0, 1};   // light 0: (1,1,1,1); set by default_light()
  Color specular{0, 0, 0, 1};  // light 0: (1,1,1,1); set by default_light()
  double constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
  glm::dvec3 spot_direction{0, 0, -1};  // same space as position
  double spot_cutoff_deg = 180;         // [0,90] or exactly 180 (no spot)
  double spot_exponent = 0;             // [0,128]

  bool directional() const { return position.w == 0; }
  bool spot() const { return spot_cutoff_deg != 180; }
  bool attenuated() const {
    return constant_attenuation != 1 || linear_attenuation != 0 || quadratic_attenuation != 0;
  }

  friend bool operator==(const Light&, const Light&) = default;
};

// GL_LIGHTi's initial state (Table 2.10): light 0 is white, lights 1-7 black.
Light default_light(int index);

struct Material {
  Color ambient{0.2, 0.2, 0.2, 1};
  Color diffuse{0.8, 0.8, 0.8, 1};  // its alpha is the fragment's alpha
  Color specular{0, 0, 0, 1};
  Color emission{0, 0, 0, 1};
  double shininess = 0;  // [0,128]

  friend bool operator==(const Material&, const Material&) = default;
};

enum class ShapeKind {
  sphere, cube, cone, cylinder, torus, disk, square, teapot,
  tetrahedron, octahedron, dodecahedron, icosahedron, mesh, model
};

// Every shape's parameters in one struct; the parser fills the defaults of
// the shape's kind (docs/SCENE.md's shape table) and leaves the rest as here.
struct Shape {
  ShapeKind kind = ShapeKind::sphere;
  double radius = 1;        // sphere, cylinder
  double size = 1;          // cube, teapot
  double base = 1;          // cone
  double height = 1;        // cone, cylinder
  double inner_radius = 0;  // torus (0.25), disk (0)
  double outer_radius = 1;  // torus, disk
  int slices = 32;          // sphere, cone, cylinder, disk
  int stacks = 16;          // sphere (16), cone (8), cylinder (1)
  int sides = 16;           // torus
  int rings = 32;           // torus
  int loops = 1;            // disk
  std::array<int, 2> subdivisions{1, 1};  // square
  // mesh: flat arrays, x,y,z per vertex; normals empty or the same count;
  // indices empty (consecutive triples) or triangles.
  std::vector<double> positions, normals;
  std::vector<std::uint32_t> indices;
  // model: a stored file's id (docs/MODELS.md); fit scales it into the unit
  // sphere about the origin. model_triangles is the catalog's count, filled
  // by the validator (not part of the JSON).
  std::string model;
  bool fit = true;
  std::int64_t model_triangles = 0;

  friend bool operator==(const Shape&, const Shape&) = default;
};

// A shape of the kind with the defaults of docs/SCENE.md's shape table.
Shape default_shape(ShapeKind kind);

struct TransformStep {
  enum class Kind { translate, rotate, scale, matrix } kind = Kind::translate;
  // translate/scale: x,y,z in [0..2]; rotate: angle_deg, x, y, z;
  // matrix: 16 numbers, column-major.
  std::array<double, 16> values{};

  friend bool operator==(const TransformStep&, const TransformStep&) = default;
};

struct Object {
  Shape shape;
  std::vector<TransformStep> transform;  // applied in order, like successive glTranslate/...
  Material material;
  Material back_material;  // used for back faces when lightModel.twoSide
  ShadeModel shade_model = ShadeModel::smooth;  // the scene's unless overridden
  ObjectDetail detail = ObjectDetail::scene;     // glint
  FrontFace front_face = FrontFace::ccw;         // glFrontFace, set before the object is drawn

  friend bool operator==(const Object&, const Object&) = default;
};

struct Scene {
  int width = 512, height = 512;
  Color background{0, 0, 0, 1};
  int samples = 1;
  ImageFormat format = ImageFormat::png;
  int png_compression = 1;  // glint: 0..9; absent: Limits::default_png_compression
  RendererKind renderer = RendererKind::gl;
  Detail detail = Detail::fixed;  // glint: the objects' default
  double max_pixel_error = 0.5;   // glint: what detail "auto" keeps the geometric error under
  double max_shading_error = 1;   // glint: what it keeps a square's per-vertex lighting error under (mean, 8-bit levels)
  ShadeModel shade_model = ShadeModel::smooth;
  // glEnable(GL_LIGHTING). Disabled: each object in one colour, its front
  // material's diffuse (docs/SCENE.md, "Lighting off").
  bool lighting = true;
  Camera camera;
  LightModel light_model;
  std::vector<Light> lights{default_light(0)};
  std::vector<Object> objects;
  // glint: the contributions drawn (api/terms.h), sorted; empty: all of them.
  std::vector<std::string> terms;

  friend bool operator==(const Scene&, const Scene&) = default;
};

// The object's modelling matrix: its transform steps composed in CTM order
// (each step post-multiplies, as glTranslate/glRotate/glScale/glMultMatrix do).
glm::dmat4 model_matrix(const std::vector<TransformStep>& steps);

// v / max |v_i|: the same direction, of a length (1 to sqrt 3) whose square
// neither overflows nor underflows, for vectors of any magnitude; zero (and
// a non-finite vector) as it is.
glm::dvec3 rescaled(const glm::dvec3& v);
// v / |v| for any magnitude (1e300 as well as 1e-300); zero stays zero.
glm::dvec3 normalized(const glm::dvec3& v);
// |v| without overflow or underflow in the squares.
double length_of(const glm::dvec3& v);

// gluLookAt, gluPerspective / glOrtho, in double precision.
glm::dmat4 view_matrix(const Camera& camera);
glm::dmat4 projection_matrix(const Camera& camera, int width, int height);

}  // namespace glint
