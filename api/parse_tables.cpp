// The contract's tables (docs/SCENE.md, docs/LIGHTING.md): every key
// of every JSON object, its type, range, enum values, GL name and meaning,
// bound to the model member it fills. A table, so longer than most files.
#include <cassert>

#include "api/schema.h"

namespace glint {
namespace {

using T = ValueType;

constexpr std::string_view kShadeModelNames[] = {"flat", "smooth", "phong"};
constexpr std::string_view kProjectionNames[] = {"perspective", "ortho"};
constexpr std::string_view kColorControlNames[] = {"single", "separateSpecular"};
constexpr std::string_view kSpecularTermNames[] = {"halfVector", "reflection"};
constexpr std::string_view kImageFormatNames[] = {"png", "png16", "exr"};
constexpr std::string_view kLightSpaceNames[] = {"world", "eye"};
constexpr std::string_view kRendererNames[] = {"gl", "reference"};
constexpr std::string_view kDetailNames[] = {"fixed", "auto"};
constexpr std::string_view kObjectDetailNames[] = {"scene", "fixed", "auto"};
constexpr std::string_view kFrontFaceNames[] = {"ccw", "cw"};
constexpr std::string_view kShapeKindNames[] = {
    "sphere", "cube",        "cone",       "cylinder",     "torus",       "disk", "square",
    "teapot", "tetrahedron", "octahedron", "dodecahedron", "icosahedron", "mesh",
    "model"};

constexpr double kMaxTess = kMaxTessellation;

constexpr Field<Scene> kSceneFields[] = {
    {{.name = "width", .type = T::integer, .gl_name = "glViewport",
      .description = "image width in pixels", .min = 1, .max_limit = LimitRef::max_width},
     &Scene::width},
    {{.name = "height", .type = T::integer, .gl_name = "glViewport",
      .description = "image height in pixels", .min = 1, .max_limit = LimitRef::max_height},
     &Scene::height},
    {{.name = "background", .type = T::color, .gl_name = "glClearColor",
      .description = "clear colour"},
     &Scene::background},
    {{.name = "samples", .type = T::integer, .gl_name = "GL_SAMPLES",
      .description = "multisample count: a power of two up to GL_MAX_SAMPLES (never lowered)",
      .min = 1, .max_limit = LimitRef::max_samples, .power_of_two = true},
     &Scene::samples},
    {{.name = "format", .type = T::string,
      .description = "png: 8-bit; png16: 16-bit; exr: 32-bit float; RGB when every pixel is opaque, else RGBA",
      .enum_values = kImageFormatNames},
     &Scene::format},
    {{.name = "pngCompression", .type = T::integer,
      .description = "glint: zlib-style level of the PNG encoder, 0 (none, fastest) to 9 "
                     "(smallest); the same pixels at every level; default: the server's "
                     "(--png-compression)",
      .min = 0, .max = 9},
     &Scene::png_compression},
    {{.name = "renderer", .type = T::string,
      .description = "glint: gl (the OpenGL pipeline) or reference (the exact CPU ray caster in "
                     "double precision, 8x8 supersampled: the ground truth for error)",
      .enum_values = kRendererNames},
     &Scene::renderer},
    {{.name = "detail", .type = T::string,
      .description = "glint: the objects' default tessellation: fixed (their slices, stacks, "
                     "sides, rings, subdivisions) or auto (chosen per object from its projected "
                     "size so that the geometric error stays under maxPixelError pixels; "
                     "it chooses them over any an object gives, unless the object's detail "
                     "is fixed)",
      .enum_values = kDetailNames},
     &Scene::detail},
    {{.name = "maxPixelError", .type = T::number,
      .description = "glint: with detail auto, the largest geometric error allowed, in pixels "
                     "of the image (default 0.5)",
      .min = 0, .min_exclusive = true},
     &Scene::max_pixel_error},
    {{.name = "maxShadingError", .type = T::number,
      .description = "glint: with detail auto, the mean error in 8-bit levels allowed from "
                     "lighting a square per vertex (flat, smooth) rather than per pixel: its "
                     "subdivisions are chosen for it (default 1)",
      .min = 0, .min_exclusive = true},
     &Scene::max_shading_error},
    {{.name = "shadeModel", .type = T::string, .gl_name = "glShadeModel",
      .description = "flat, smooth (Gouraud) or phong (per fragment); objects may override",
      .enum_values = kShadeModelNames},
     &Scene::shade_model},
    {{.name = "lighting", .type = T::boolean, .gl_name = "glEnable(GL_LIGHTING)",
      .description = "false: no lighting; each object is drawn in one colour, its front "
                     "material's diffuse (RGBA, clamped), on both sides; lights and materials "
                     "are still validated",
      .canonical_omits_default = true},
     &Scene::lighting},
    {{.name = "camera", .type = T::object, .description = "the viewing and projection transforms",
      .custom = true}},
    {{.name = "lightModel", .type = T::object, .gl_name = "glLightModel",
      .description = "global lighting state", .custom = true}},
    {{.name = "lights", .type = T::array, .gl_name = "GL_LIGHTi",
      .description = "at most 8; entry i is GL_LIGHTi; absent: one light with light 0's "
                     "defaults; []: no lights",
      .custom = true}},
    {{.name = "materials", .type = T::map,
      .description = "named materials, usable by name in objects", .custom = true}},
    {{.name = "objects", .type = T::array, .description = "what is drawn, in order",
      .custom = true}},
    {{.name = "terms", .type = T::array,
      .description = "glint: draw only these contributions of the lighting equation: "
                     "\"emission\", \"globalAmbient\" (a_cm·a_cs), \"ambient\", \"diffuse\", "
                     "\"specular\" (of every light), \"light:N\" (all of lights[N]); a union, "
                     "clamped after the sum; absent: all (docs/LIGHTING.md)",
      .custom = true}},
};

constexpr Field<Camera> kCameraFields[] = {
    {{.name = "eye", .type = T::vec3, .gl_name = "gluLookAt", .description = "eye position"},
     &Camera::eye},
    {{.name = "center", .type = T::vec3, .gl_name = "gluLookAt",
      .description = "point looked at; differs from eye"},
     &Camera::center},
    {{.name = "up", .type = T::vec3, .gl_name = "gluLookAt",
      .description = "up direction; not parallel to center - eye"},
     &Camera::up},
    {{.name = "projection", .type = T::string, .description = "perspective or ortho",
      .enum_values = kProjectionNames},
     &Camera::projection},
    {{.name = "fovy", .type = T::number, .gl_name = "gluPerspective",
      .description = "vertical field of view in degrees (perspective); aspect is width/height",
      .min = 0, .min_exclusive = true, .max = 180, .max_exclusive = true},
     &Camera::fovy_deg},
    {{.name = "left", .type = T::number, .gl_name = "glOrtho", .description = "ortho only"},
     &Camera::left},
    {{.name = "right", .type = T::number, .gl_name = "glOrtho",
      .description = "ortho only; differs from left"},
     &Camera::right},
    {{.name = "bottom", .type = T::number, .gl_name = "glOrtho", .description = "ortho only"},
     &Camera::bottom},
    {{.name = "top", .type = T::number, .gl_name = "glOrtho",
      .description = "ortho only; differs from bottom"},
     &Camera::top},
    {{.name = "near", .type = T::number, .gl_name = "zNear",
      .description = "near plane distance; > 0 for perspective"},
     &Camera::near_plane},
    {{.name = "far", .type = T::number, .gl_name = "zFar",
      .description = "far plane distance; > near for perspective, differs from near for ortho"},
     &Camera::far_plane},
};

constexpr Field<LightModel> kLightModelFields[] = {
    {{.name = "ambient", .type = T::color, .gl_name = "GL_LIGHT_MODEL_AMBIENT",
      .description = "global ambient light"},
     &LightModel::ambient},
    {{.name = "localViewer", .type = T::boolean, .gl_name = "GL_LIGHT_MODEL_LOCAL_VIEWER",
      .description = "view direction from the vertex to the eye instead of +z"},
     &LightModel::local_viewer},
    {{.name = "twoSide", .type = T::boolean, .gl_name = "GL_LIGHT_MODEL_TWO_SIDE",
      .description = "light back faces with the back material and the reversed normal"},
     &LightModel::two_side},
    {{.name = "colorControl", .type = T::string, .gl_name = "GL_LIGHT_MODEL_COLOR_CONTROL",
      .description = "single, or separateSpecular (specular added after texturing)",
      .enum_values = kColorControlNames},
     &LightModel::color_control},
    {{.name = "specularTerm", .type = T::string,
      .description = "halfVector: GL's (n·h)^s; reflection: the lecture's (r·v)^s",
      .enum_values = kSpecularTermNames},
     &LightModel::specular_term},
};

constexpr Field<Light> kLightFields[] = {
    {{.name = "enabled", .type = T::boolean, .gl_name = "glEnable(GL_LIGHTi)",
      .description = "whether the light shines"},
     &Light::enabled},
    {{.name = "position", .type = T::vec4, .gl_name = "GL_POSITION",
      .description = "homogeneous [x,y,z,w]: w = 0 directional (from that direction), else a "
                     "point"},
     &Light::position},
    {{.name = "space", .type = T::string,
      .description = "world: carried by the viewing transform; eye: eye coordinates",
      .enum_values = kLightSpaceNames},
     &Light::space},
    {{.name = "color", .type = T::color,
      .description = "shorthand: sets ambient, diffuse and specular (an explicit one wins)",
      .custom = true}},
    {{.name = "ambient", .type = T::color, .gl_name = "GL_AMBIENT",
      .description = "ambient intensity"},
     &Light::ambient},
    {{.name = "diffuse", .type = T::color, .gl_name = "GL_DIFFUSE",
      .description = "diffuse intensity; light 0: white, lights 1-7: black"},
     &Light::diffuse},
    {{.name = "specular", .type = T::color, .gl_name = "GL_SPECULAR",
      .description = "specular intensity; light 0: white, lights 1-7: black"},
     &Light::specular},
    {{.name = "constantAttenuation", .type = T::number, .gl_name = "GL_CONSTANT_ATTENUATION",
      .description = "k0 of 1/(k0 + k1 d + k2 d²), point lights only; k0..k2 not all 0",
      .min = 0},
     &Light::constant_attenuation},
    {{.name = "linearAttenuation", .type = T::number, .gl_name = "GL_LINEAR_ATTENUATION",
      .description = "k1 of 1/(k0 + k1 d + k2 d²)", .min = 0},
     &Light::linear_attenuation},
    {{.name = "quadraticAttenuation", .type = T::number, .gl_name = "GL_QUADRATIC_ATTENUATION",
      .description = "k2 of 1/(k0 + k1 d + k2 d²)", .min = 0},
     &Light::quadratic_attenuation},
    {{.name = "spotDirection", .type = T::vec3, .gl_name = "GL_SPOT_DIRECTION",
      .description = "in the same space as position; non-zero for a spotlight"},
     &Light::spot_direction},
    {{.name = "spotCutoff", .type = T::number, .gl_name = "GL_SPOT_CUTOFF",
      .description = "half-angle of the cone in degrees; 180: no spotlight", .min = 0,
      .max = kMaxSpotCutoffDeg, .or_180 = true},
     &Light::spot_cutoff_deg},
    {{.name = "spotExponent", .type = T::number, .gl_name = "GL_SPOT_EXPONENT",
      .description = "focus of the spotlight: cos^exponent", .min = 0, .max = kMaxSpotExponent},
     &Light::spot_exponent},
};

constexpr Field<Material> kMaterialFields[] = {
    {{.name = "color", .type = T::color, .gl_name = "GL_AMBIENT_AND_DIFFUSE",
      .description = "shorthand: sets ambient and diffuse (an explicit one wins)",
      .custom = true}},
    {{.name = "ambient", .type = T::color, .gl_name = "GL_AMBIENT",
      .description = "ambient reflectance"},
     &Material::ambient},
    {{.name = "diffuse", .type = T::color, .gl_name = "GL_DIFFUSE",
      .description = "diffuse reflectance; its alpha is the fragment's alpha"},
     &Material::diffuse},
    {{.name = "specular", .type = T::color, .gl_name = "GL_SPECULAR",
      .description = "specular reflectance"},
     &Material::specular},
    {{.name = "emission", .type = T::color, .gl_name = "GL_EMISSION",
      .description = "emitted colour, added unlit"},
     &Material::emission},
    {{.name = "shininess", .type = T::number, .gl_name = "GL_SHININESS",
      .description = "specular exponent", .min = 0, .max = kMaxShininess},
     &Material::shininess},
};

constexpr Field<Object> kObjectFields[] = {
    {{.name = "shape", .type = T::string,
      .description = "required: the kind of shape; its parameters stand beside it in the object",
      .enum_values = kShapeKindNames, .custom = true}},
    {{.name = "transform", .type = T::array, .gl_name = "glMultMatrix",
      .description = "steps applied in order, as successive glTranslate/glRotate/glScale/"
                     "glMultMatrix calls",
      .custom = true}},
    {{.name = "material", .type = T::object, .gl_name = "glMaterial",
      .description = "a material, or the name of one in /materials", .custom = true}},
    {{.name = "backMaterial", .type = T::object, .gl_name = "GL_BACK",
      .description = "for back faces when lightModel.twoSide; default: the material",
      .custom = true}},
    {{.name = "shadeModel", .type = T::string, .gl_name = "glShadeModel",
      .description = "default: the scene's", .enum_values = kShadeModelNames},
     &Object::shade_model},
    {{.name = "detail", .type = T::string,
      .description = "glint: scene (the scene's detail, the default), fixed or auto; with auto "
                     "the curved parameters (slices, sphere stacks, sides, rings; a square's "
                     "subdivisions) are chosen for maxPixelError and may not be given",
      .enum_values = kObjectDetailNames},
     &Object::detail},
    {{.name = "frontFace", .type = T::string, .gl_name = "glFrontFace",
      .description = "which window-space winding is a front face: ccw (GL's default) or cw "
                     "(GLUT's teapot is wound cw: with twoSide, cw lights its outside with the "
                     "material)",
      .enum_values = kFrontFaceNames, .canonical_omits_default = true},
     &Object::front_face},
};

// Shape parameters. Minimums give a real surface: GLUT and GLU accept fewer
// slices, but fewer than 3 around an axis (or 2 sphere stacks) is no solid.
constexpr FieldSpec kPositive = {.type = T::number, .min = 0, .min_exclusive = true};

constexpr FieldSpec positive(std::string_view name, std::string_view description) {
  FieldSpec spec = kPositive;
  spec.name = name;
  spec.description = description;
  return spec;
}

constexpr FieldSpec count(std::string_view name, double min, std::string_view description) {
  return {.name = name, .type = T::integer, .description = description, .min = min,
          .max = kMaxTess};
}

constexpr Field<Shape> kRadius = {positive("radius", "radius"), &Shape::radius};
constexpr Field<Shape> kSize = {positive("size", "edge length / scale"), &Shape::size};
constexpr Field<Shape> kHeight = {positive("height", "extent along +z"), &Shape::height};
constexpr Field<Shape> kOuterRadius = {positive("outerRadius", "outer radius"),
                                       &Shape::outer_radius};
constexpr Field<Shape> kSlices = {count("slices", 3, "subdivisions around the z axis"),
                                  &Shape::slices};

// GLU 9.0 keeps a 240-entry sin/cos cache and cuts gluCylinder and gluDisk
// at 239 slices whatever it is asked; glint says so instead.
constexpr Field<Shape> kGluSlices = {
    {.name = "slices", .type = T::integer,
     .description = "subdivisions around the z axis (GLU draws at most 239)", .min = 3,
     .max = kMaxGluSlices},
    &Shape::slices};

constexpr Field<Shape> kSphere[] = {
    kRadius, kSlices, {count("stacks", 2, "subdivisions along the z axis"), &Shape::stacks}};
constexpr Field<Shape> kCube[] = {kSize};
constexpr Field<Shape> kCone[] = {
    {positive("base", "radius of the base (at z = 0)"), &Shape::base}, kHeight, kSlices,
    {count("stacks", 1, "subdivisions along the z axis"), &Shape::stacks}};
constexpr Field<Shape> kCylinder[] = {
    kRadius, kHeight, kGluSlices,
    {count("stacks", 1, "subdivisions along the z axis"), &Shape::stacks}};
constexpr Field<Shape> kTorus[] = {
    {positive("innerRadius", "radius of the tube"), &Shape::inner_radius}, kOuterRadius,
    {count("sides", 3, "subdivisions around the tube"), &Shape::sides},
    {count("rings", 3, "subdivisions around the torus"), &Shape::rings}};
constexpr Field<Shape> kDisk[] = {
        {{.name = "innerRadius", .type = T::number, .description = "radius of the hole; < outerRadius",
      .min = 0},
     &Shape::inner_radius},
    kOuterRadius, kGluSlices, {count("loops", 1, "concentric rings"), &Shape::loops}};
constexpr Field<Shape> kSquare[] = {
        {{.name = "subdivisions", .type = T::int_pair, .description = "[n, m] quads along x and y",
      .min = 1, .max = kMaxTess},
     &Shape::subdivisions}};
constexpr Field<Shape> kTeapot[] = {kSize};
constexpr std::span<const Field<Shape>> kSolid;  // no parameters
constexpr Field<Shape> kMesh[] = {
        {{.name = "positions", .type = T::number_array,
      .description = "required: x,y,z per vertex"},
     &Shape::positions},
    {{.name = "normals", .type = T::number_array,
      .description = "x,y,z per vertex, as many as positions; absent: area-weighted"},
     &Shape::normals},
    {{.name = "indices", .type = T::index_array,
      .description = "three per triangle, each < the vertex count; absent: consecutive triples"},
     &Shape::indices},
};

// The model's id is hand-read (api/parse_object.cpp: a string looked up in
// Limits::models), so it is custom; fit is a plain boolean.
constexpr Field<Shape> kModel[] = {
    {{.name = "model", .type = T::string,
      .description = "required: the id POST /v1/models gave (\"sha256:<64 hex>\"; the CLI: a "
                     "--model NAME)", .custom = true}},
    {{.name = "fit", .type = T::boolean,
      .description = "centre the model's bounds at the origin and scale them into the unit "
                     "sphere (before the transform); false: the file's own coordinates"},
     &Shape::fit},
};

constexpr ShapeSpec kShapeSpecs[] = {
    {ShapeKind::sphere, "glutSolidSphere"},   {ShapeKind::cube, "glutSolidCube"},
    {ShapeKind::cone, "glutSolidCone"},       {ShapeKind::cylinder, "gluCylinder with caps"},
    {ShapeKind::torus, "glutSolidTorus"},     {ShapeKind::disk, "gluDisk"},
    {ShapeKind::square, "twDrawUnitSquare"},  {ShapeKind::teapot, "glutSolidTeapot"},
    {ShapeKind::tetrahedron, "glutSolidTetrahedron"},
    {ShapeKind::octahedron, "glutSolidOctahedron"},
    {ShapeKind::dodecahedron, "glutSolidDodecahedron"},
    {ShapeKind::icosahedron, "glutSolidIcosahedron"},
    {ShapeKind::mesh, "your own triangles"},
    {ShapeKind::model, "an uploaded OBJ, PLY, STL, OFF or glTF 2 file (docs/MODELS.md)"},
};

constexpr TransformStepSpec kStepSpecs[] = {
    {TransformStep::Kind::translate, "translate", 3, "glTranslate", "[x, y, z]"},
    {TransformStep::Kind::rotate, "rotate", 4, "glRotate",
     "[angleDegrees, x, y, z]: counter-clockwise about the axis, which is normalized"},
    {TransformStep::Kind::scale, "scale", 3, "glScale", "[x, y, z] or one number; no zero"},
    {TransformStep::Kind::matrix, "matrix", 16, "glMultMatrix",
     "16 numbers, column-major; the upper 3x3 invertible"},
};

}  // namespace

template <>
std::span<const std::string_view> enum_names<ShadeModel>() { return kShadeModelNames; }
template <>
std::span<const std::string_view> enum_names<Projection>() { return kProjectionNames; }
template <>
std::span<const std::string_view> enum_names<ColorControl>() { return kColorControlNames; }
template <>
std::span<const std::string_view> enum_names<SpecularTerm>() { return kSpecularTermNames; }
template <>
std::span<const std::string_view> enum_names<ImageFormat>() { return kImageFormatNames; }
template <>
std::span<const std::string_view> enum_names<LightSpace>() { return kLightSpaceNames; }
template <>
std::span<const std::string_view> enum_names<RendererKind>() { return kRendererNames; }
template <>
std::span<const std::string_view> enum_names<Detail>() { return kDetailNames; }
template <>
std::span<const std::string_view> enum_names<ObjectDetail>() { return kObjectDetailNames; }
template <>
std::span<const std::string_view> enum_names<ShapeKind>() { return kShapeKindNames; }
template <>
std::span<const std::string_view> enum_names<FrontFace>() { return kFrontFaceNames; }

std::span<const Field<Scene>> scene_fields() { return kSceneFields; }
std::span<const Field<Camera>> camera_fields() { return kCameraFields; }
std::span<const Field<LightModel>> light_model_fields() { return kLightModelFields; }
std::span<const Field<Light>> light_fields() { return kLightFields; }
std::span<const Field<Material>> material_fields() { return kMaterialFields; }
std::span<const Field<Object>> object_fields() { return kObjectFields; }
std::span<const ShapeSpec> shape_specs() { return kShapeSpecs; }
std::span<const TransformStepSpec> transform_step_specs() { return kStepSpecs; }

std::span<const Field<Shape>> shape_fields(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::sphere: return kSphere;
    case ShapeKind::cube: return kCube;
    case ShapeKind::cone: return kCone;
    case ShapeKind::cylinder: return kCylinder;
    case ShapeKind::torus: return kTorus;
    case ShapeKind::disk: return kDisk;
    case ShapeKind::square: return kSquare;
    case ShapeKind::teapot: return kTeapot;
    case ShapeKind::mesh: return kMesh;
    case ShapeKind::model: return kModel;
    case ShapeKind::tetrahedron:
    case ShapeKind::octahedron:
    case ShapeKind::dodecahedron:
    case ShapeKind::icosahedron: return kSolid;
  }
  assert(!"glint::shape_fields(): unknown kind");
  return kSolid;
}

double field_max(const FieldSpec& spec, const Limits& limits) {
  switch (spec.max_limit) {
    case LimitRef::max_width: return limits.max_width;
    case LimitRef::max_height: return limits.max_height;
    case LimitRef::max_samples: return limits.max_samples;
    case LimitRef::none: break;
  }
  return spec.max;
}

}  // namespace glint
