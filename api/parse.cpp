// JSON -> Scene, the top of the validator: the document, camera, light model,
// lights; objects, shapes and materials are in parse_object.cpp. Every check
// is one rule, reported with the field's JSON Pointer; all problems are
// collected, in document order.
#include "api/parse.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "api/detail.h"
#include "api/parse_internal.h"
#include "api/terms_parse.h"

namespace glint {
namespace parsing {
namespace {

std::string vec_text(const glm::dvec3& v) { return value_json(v).dump(); }

void check_perspective(Context& ctx, const std::string& pointer, const Camera& camera) {
  if (camera.near_plane <= 0)
    ctx.report(child(pointer, "near"), "out_of_range",
               "expected > 0 with a perspective projection, got " + number_text(camera.near_plane));
  else if (camera.far_plane <= camera.near_plane)
    ctx.report(child(pointer, "far"), "out_of_range",
               "expected > near (" + number_text(camera.near_plane) +
                   ") with a perspective projection, got " + number_text(camera.far_plane));
}

void check_different(Context& ctx, const std::string& pointer, std::string_view low_name,
                     double low, double high) {
  if (low != high) return;
  ctx.report(pointer, "out_of_range",
             "expected a value different from " + std::string(low_name) + " (" + number_text(low) +
                 "), got " + number_text(high));
}

// gluLookAt is singular when eye == center or up is parallel to the view
// direction (side = f × up is zero). "Parallel" allows for rounding: the sine
// of the angle between them must exceed 1e-9.
void check_view(Context& ctx, const std::string& pointer, const Camera& camera) {
  const glm::dvec3 forward = camera.center - camera.eye;
  if (forward == glm::dvec3(0)) {
    ctx.report(child(pointer, "center"), "degenerate_view",
               "expected a point different from eye " + vec_text(camera.eye) + ", got " +
                   vec_text(camera.center));
    return;
  }
  const glm::dvec3 f = rescaled(forward), u = rescaled(camera.up);  // no overflow at 1e300
  const double side = glm::length(glm::cross(f, u));
  if (!(side > 1e-9 * glm::length(f) * glm::length(u)))
    ctx.report(child(pointer, "up"), "degenerate_view",
               "expected a non-zero direction not parallel to center - eye " + vec_text(forward) +
                   ", got " + vec_text(camera.up));
}

void check_camera(Context& ctx, const std::string& pointer, const Camera& camera) {
  if (camera.projection == Projection::perspective) {
    check_perspective(ctx, pointer, camera);
  } else {
    check_different(ctx, child(pointer, "right"), "left", camera.left, camera.right);
    check_different(ctx, child(pointer, "top"), "bottom", camera.bottom, camera.top);
    check_different(ctx, child(pointer, "far"), "near", camera.near_plane, camera.far_plane);
  }
  check_view(ctx, pointer, camera);
}

constexpr auto kNoCustom = [](const auto&, const auto&, const std::string&) {};

template <class J>
Camera read_camera(Context& ctx, const std::string& pointer, const J& value) {
  Camera camera;
  if (!expect_object(ctx, pointer, value)) return camera;
  const std::size_t before = ctx.count();
  read_fields(ctx, pointer, value, camera_fields(), camera, kNoCustom);
  if (ctx.count() == before) check_camera(ctx, pointer, camera);  // no cascades from bad fields
  return camera;
}

template <class J>
LightModel read_light_model(Context& ctx, const std::string& pointer, const J& value) {
  LightModel model;
  if (expect_object(ctx, pointer, value))
    read_fields(ctx, pointer, value, light_model_fields(), model, kNoCustom);
  return model;
}

void check_light(Context& ctx, const std::string& pointer, const Light& light) {
  if (light.constant_attenuation == 0 && light.linear_attenuation == 0 &&
      light.quadratic_attenuation == 0)
    ctx.report(child(pointer, "constantAttenuation"), "zero_attenuation",
               "expected constantAttenuation, linearAttenuation and quadraticAttenuation not "
               "all 0 (1/(k0 + k1 d + k2 d²) would divide by zero), got 0, 0, 0");
  if (light.spot() && light.spot_direction == glm::dvec3(0))
    ctx.report(child(pointer, "spotDirection"), "zero_vector",
               "expected a non-zero direction for a spotlight (spotCutoff " +
                   number_text(light.spot_cutoff_deg) + "), got [0,0,0]");
}

// The color shorthand sets ambient, diffuse and specular; a colour given
// explicitly in the same light wins, whatever the key order ("color": red with
// "specular": white is a red light with white highlights, as successive
// glLightfv calls would leave it).
template <class J>
Light read_light(Context& ctx, const std::string& pointer, const J& value, int index) {
  Light light = default_light(index);
  if (!expect_object(ctx, pointer, value)) return light;
  const std::size_t before = ctx.count();
  std::optional<Color> color;
  const auto present = read_fields_and_color(ctx, pointer, value, light_fields(), light, color);
  if (color && !contains(present, "ambient")) light.ambient = *color;
  if (color && !contains(present, "diffuse")) light.diffuse = *color;
  if (color && !contains(present, "specular")) light.specular = *color;
  if (ctx.count() == before) check_light(ctx, pointer, light);
  return light;
}

template <class J>
std::vector<Light> read_lights(Context& ctx, const std::string& pointer, const J& value) {
  std::vector<Light> lights;
  if (!expect_array(ctx, pointer, value)) return {default_light(0)};
  if (value.size() > static_cast<std::size_t>(kMaxLights))
    ctx.report(pointer, "too_many_lights",
               "expected at most " + std::to_string(kMaxLights) + " lights (GL_MAX_LIGHTS), got " +
                   std::to_string(value.size()));
  for (std::size_t i = 0; i < value.size() && i < static_cast<std::size_t>(kMaxLights); ++i)
    lights.push_back(read_light(ctx, child(pointer, i), value[i], static_cast<int>(i)));
  return lights;
}

bool has_problem_at(const std::vector<Problem>& problems, std::string_view pointer) {
  return std::any_of(problems.begin(), problems.end(),
                     [&](const Problem& p) { return p.pointer == pointer; });
}

// Whole-scene limits. The pixel count is checked only when width and height
// themselves are valid (a rejected one would be counted at its default).
void check_totals(Context& ctx, const std::vector<Problem>& problems, const Scene& scene) {
  const std::int64_t pixels = std::int64_t{scene.width} * scene.height;
  const bool size_valid =
      !has_problem_at(problems, "/width") && !has_problem_at(problems, "/height");
  if (size_valid && pixels > ctx.limits().max_pixels)
    ctx.report("", "too_many_pixels",
               "expected width × height <= " + std::to_string(ctx.limits().max_pixels) +
                   " pixels (this server's limit), got " + std::to_string(scene.width) + " × " +
                   std::to_string(scene.height) + " = " + std::to_string(pixels));
  // An EXR holds the background as 32-bit floats, unclamped (a lit colour is
  // clamped to [0, 1] first): beyond float range it would be infinite.
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  const glm::dvec4& b = scene.background;
  if (scene.format == ImageFormat::exr &&
      std::max({std::abs(b.r), std::abs(b.g), std::abs(b.b), std::abs(b.a)}) > kFloatMax)
    ctx.report("/background", "out_of_range",
               "expected components within ±" + number_text(kFloatMax) +
                   " with format \"exr\" (written as 32-bit floats), got [" + number_text(b.r) + ", " +
                   number_text(b.g) + ", " + number_text(b.b) + ", " + number_text(b.a) + "]");
  // What will be drawn: with detail "auto", the counts it chooses. Not
  // counted without a limit (a worker parses what its server has checked).
  if (ctx.limits().max_triangles != kNoTriangleLimit) {
    const std::int64_t triangles = drawn_triangles(scene);
    if (triangles > ctx.limits().max_triangles)
      ctx.report("/objects", "too_many_triangles",
                 "expected at most " + std::to_string(ctx.limits().max_triangles) +
                     " triangles in all (this server's limit), got " + std::to_string(triangles));
  }
}

// Keeps the first kMaxProblems and one too_many_problems after them.
void cap_problems(std::vector<Problem>& problems) {
  const auto dropped =
      std::erase_if(problems, [](const Problem& p) { return p.code == "too_many_problems"; });
  if (problems.size() <= kMaxProblems && dropped == 0) return;
  problems.resize(kMaxProblems);
  problems.push_back({"", "too_many_problems",
                      "expected at most " + std::to_string(kMaxProblems) +
                          " problems, got more; the rest are not listed"});
}

// Objects depend on the scene's shadeModel and materials wherever they stand
// in the document, so they are read last and their problems spliced back in
// at the place of "objects".
template <class J>
void read_top_level(Context& ctx, std::vector<Problem>& problems, const J& document, Scene& scene) {
  const J* objects = nullptr;
  const J* terms = nullptr;
  std::size_t objects_at = 0;
  std::map<std::string, Material> materials;
  read_fields(ctx, "", document, scene_fields(), scene,
              [&](const Field<Scene>& field, const J& value, const std::string& pointer) {
                const std::string_view name = field.spec.name;
                if (name == "camera") scene.camera = read_camera(ctx, pointer, value);
                if (name == "lightModel") scene.light_model = read_light_model(ctx, pointer, value);
                if (name == "lights") scene.lights = read_lights(ctx, pointer, value);
                if (name == "materials") materials = read_materials(ctx, pointer, value);
                if (name == "objects") objects = &value, objects_at = problems.size();
                if (name == "terms") terms = &value;
              });
  // Read after the lights, wherever it stands: "light:N" must name one.
  if (terms != nullptr) scene.terms = read_terms(ctx, "/terms", *terms, scene.lights.size());
  if (objects == nullptr) return;
  std::vector<Problem> object_problems;
  Context object_ctx(ctx.limits(), object_problems);
  scene.objects =
      read_objects(object_ctx, "/objects", *objects, ObjectDefaults{scene.shade_model, &materials});
  problems.insert(problems.begin() + static_cast<std::ptrdiff_t>(objects_at),
                  object_problems.begin(), object_problems.end());
}

// Under detail "auto" the counts auto chooses are not the scene's (a
// scene-wide auto overrides any an object gives): reset to the kind's
// defaults, so that scenes drawn the same are equal, canonical text included.
// So are auto's targets when no object is automatic.
void reset_auto_parameters(Scene& scene) {
  if (!any_automatic(scene)) {
    const Scene defaults;
    scene.max_pixel_error = defaults.max_pixel_error;
    scene.max_shading_error = defaults.max_shading_error;
  }
  for (Object& object : scene.objects) {
    if (!is_automatic(scene, object)) continue;
    const std::span<const std::string_view> chosen = auto_parameters(object.shape.kind);
    const Shape defaults = default_shape(object.shape.kind);
    for (const Field<Shape>& field : shape_fields(object.shape.kind)) {
      if (std::find(chosen.begin(), chosen.end(), field.spec.name) == chosen.end()) continue;
      std::visit(
          [&](auto member) {
            if constexpr (!std::is_same_v<decltype(member), std::monostate>)
              object.shape.*member = defaults.*member;
          },
          field.member);
    }
  }
}

template <class J>
ParseResult parse_document(const J& document, const Limits& limits) {
  ParseResult result;
  Context ctx(limits, result.problems);
  Scene scene = default_scene(limits);
  if (!expect_object(ctx, "", document)) return result;
  read_top_level(ctx, result.problems, document, scene);
  reset_auto_parameters(scene);
  check_totals(ctx, result.problems, scene);
  cap_problems(result.problems);
  if (result.ok()) result.scene = std::move(scene);
  return result;
}

}  // namespace
}  // namespace parsing

Scene default_scene(const Limits& limits) {
  Scene scene;
  scene.png_compression = limits.default_png_compression;
  return scene;
}

ParseResult parse_scene(const nlohmann::json& document, const Limits& limits) {
  return parsing::parse_document(document, limits);
}

ParseResult parse_scene(const nlohmann::ordered_json& document, const Limits& limits) {
  return parsing::parse_document(document, limits);
}

std::string to_string(const Problem& problem) {
  return (problem.pointer.empty() ? std::string("(document)") : problem.pointer) + ": " +
         problem.code + ": " + problem.message;
}

}  // namespace glint
