// The validator for what is drawn: objects, shapes (with the parameters of
// their kind only), transform steps and materials (inline or by name).
#include <algorithm>
#include <cmath>
#include <optional>

#include "api/bundled_models.h"
#include "api/classic_materials.h"
#include "api/detail.h"
#include "api/model_catalog.h"
#include "api/parse_internal.h"

namespace glint::parsing {
namespace {

// At most this many of the user's material names are listed in a message.
constexpr std::size_t kMaxNamesListed = 8;

// A name, or a map entry's key (std::views::keys over a std::map does not
// compile with clang 14 and libstdc++ 12, the asan preset's pair).
template <class Name>
const Name& name_of(const Name& name) {
  return name;
}
template <class Key, class Value>
const Key& name_of(const std::pair<const Key, Value>& entry) {
  return entry.first;
}

// "\"brass\", \"steel\"", or past kMaxNamesListed "one of 20000 names:
// \"a\", \"b\", ..., \"h\", ..." (in the range's order): bounded whatever the count.
// Names: names, or a map whose keys are the names.
template <class Names>
std::string names_text(const Names& names, std::size_t count) {
  if (count == 0) return "none defined";
  std::string text = count > kMaxNamesListed ? "one of " + std::to_string(count) + " names: " : std::string();
  std::size_t listed = 0;
  for (const auto& entry : names) {
    if (listed == kMaxNamesListed) return text + ", ...";
    text += (listed++ == 0 ? "" : ", ") + json_quoted(name_of(entry));
  }
  return text;
}

// The classic table's names, all of them: a fixed list, bounded.
std::vector<std::string_view> classic_names() {
  std::vector<std::string_view> names;
  for (const ClassicMaterial& entry : classic_materials()) names.push_back(entry.name);
  return names;
}

// A near miss among the names that could be meant: the scene's own while
// they are few (each comparison costs the name's length squared), and the
// classic table's.
std::string material_suggestion(std::string_view name,
                                const std::map<std::string, Material>& materials) {
  std::vector<std::string_view> names;
  if (materials.size() <= kMaxNamesListed)
    for (const auto& entry : materials) names.push_back(entry.first);
  for (std::string_view classic : classic_names()) names.push_back(classic);
  return did_you_mean(name, names);
}

std::string shape_names() { return join_quoted(enum_names<ShapeKind>()); }

// A material's color shorthand sets ambient and diffuse (GL_AMBIENT_AND_DIFFUSE);
// an explicit ambient or diffuse in the same material wins, as for lights.
template <class J>
Material read_material(Context& ctx, const std::string& pointer, const J& value) {
  Material material;
  if (!expect_object(ctx, pointer, value)) return material;
  std::optional<Color> color;
  const auto present =
      read_fields_and_color(ctx, pointer, value, material_fields(), material, color);
  if (color && !contains(present, "ambient")) material.ambient = *color;
  if (color && !contains(present, "diffuse")) material.diffuse = *color;
  return material;
}

template <class J>
Material read_material_ref(Context& ctx, const std::string& pointer, const J& value,
                           const ObjectDefaults& defaults) {
  if (value.is_object()) return read_material(ctx, pointer, value);
  if (!value.is_string()) {
    report_wrong_type(ctx, pointer, "material object or the name of one (string)", value);
    return {};
  }
  const std::string& name = value.template get_ref<const std::string&>();
  // The scene's own names win over the classic table's.
  const auto found = defaults.materials->find(name);
  if (found != defaults.materials->end()) return found->second;
  if (const std::optional<Material> classic = classic_material(name)) return *classic;
  if (ctx.full()) {  // counted, not listed
    ctx.report(pointer, "unknown_material", {});
    return {};
  }
  const std::vector<std::string_view> classic = classic_names();
  ctx.report(pointer, "unknown_material",
             "expected the name of a material in /materials (" +
                 names_text(*defaults.materials, defaults.materials->size()) +
                 ") or of a classic material (" + names_text(classic, classic.size()) +
                 "; docs/SCENE.md lists them), got " + json_quoted(name) +
                 material_suggestion(name, *defaults.materials));
  return {};
}

void check_disk(Context& ctx, const std::string& pointer, const Shape& shape) {
  if (shape.inner_radius < shape.outer_radius) return;
  ctx.report(child(pointer, "innerRadius"), "out_of_range",
             "expected < outerRadius (" + number_text(shape.outer_radius) + "), got " +
                 number_text(shape.inner_radius));
}

void check_indices(Context& ctx, const std::string& pointer, const Shape& shape) {
  const std::size_t vertices = shape.positions.size() / 3;
  if (shape.indices.empty() || shape.indices.size() % 3 != 0) {
    ctx.report(pointer, "wrong_length",
               "expected a non-empty multiple of 3 indices (whole triangles), got " +
                   std::to_string(shape.indices.size()));
    return;
  }
  for (std::size_t i = 0; i < shape.indices.size(); ++i)
    if (shape.indices[i] >= vertices)
      ctx.report(child(pointer, i), "out_of_range",
                 "expected an index < the vertex count " + std::to_string(vertices) + ", got " +
                     std::to_string(shape.indices[i]));
}

void check_mesh(Context& ctx, const std::string& pointer,
                const std::vector<std::string_view>& present, const Shape& shape) {
  const std::string positions = child(pointer, "positions");
  const std::size_t count = shape.positions.size();
  if (!contains(present, "positions"))
    return ctx.report(positions, "missing_field",
                      "expected positions (required for a mesh): x,y,z per vertex, got nothing");
  if (count == 0 || count % 3 != 0)
    return ctx.report(positions, "wrong_length",
                      "expected a non-empty multiple of 3 numbers (x,y,z per vertex), got " +
                          std::to_string(count));
  if (contains(present, "normals") && shape.normals.size() != count)
    ctx.report(child(pointer, "normals"), "wrong_length",
               "expected " + std::to_string(count) + " numbers (as many as positions), got " +
                   std::to_string(shape.normals.size()));
  if (contains(present, "indices"))
    check_indices(ctx, child(pointer, "indices"), shape);
  else if (count % 9 != 0)
    ctx.report(positions, "wrong_length",
               "expected whole triangles without indices: a multiple of 9 numbers, got " +
                   std::to_string(count));
}

// A model names a file in the catalog (Limits::models): its triangles are
// the catalog's count, so the triangle limit sees them before any work.
template <class J>
void read_model_id(Context& ctx, const std::string& pointer, const J& value, Shape& shape) {
  if (!value.is_string()) return report_wrong_type(ctx, pointer, "string (a model id)", value);
  const std::string& id = value.template get_ref<const std::string&>();
  const ModelCatalog* catalog = ctx.limits().models;
  std::optional<ModelInfo> info = catalog != nullptr && !id.empty() ? catalog->find(id) : std::nullopt;
  if (const BundledModel* bundled = info ? nullptr : find_bundled_model(id)) info = bundled->info;  // built in
  if (!info)
    return ctx.report(pointer, "unknown_model",
                      "expected the id of a stored model (upload the file first: POST /v1/models "
                      "with the file as the body answers its id; the CLI: --model NAME=FILE), got " +
                          json_quoted(id));
  shape.model = id;
  shape.model_triangles = info->triangles;
}

template <class J>
std::optional<ShapeKind> read_shape_kind(Context& ctx, const std::string& pointer, const J& value) {
  int index = 0;
  if (!read_enum(ctx, pointer, find_field(object_fields(), "shape")->spec, value, index))
    return std::nullopt;
  return static_cast<ShapeKind>(index);
}

// The object's kind, looked up without reporting: its problems are reported
// where "shape" stands in the document.
template <class J>
std::optional<ShapeKind> peek_shape_kind(const J& object) {
  const auto shape = object.find("shape");
  if (shape == object.end() || !shape->is_string()) return std::nullopt;
  const auto names = enum_names<ShapeKind>();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == shape->template get_ref<const typename J::string_t&>())
      return static_cast<ShapeKind>(i);
  return std::nullopt;
}

bool is_any_shape_parameter(std::string_view key) {
  for (const ShapeSpec& spec : shape_specs())
    if (find_field(shape_fields(spec.kind), key) != nullptr) return true;
  return false;
}

std::vector<std::string_view> object_keys(std::optional<ShapeKind> kind) {
  std::vector<std::string_view> names = field_names(object_fields());
  if (kind)
    for (std::string_view name : field_names(shape_fields(*kind))) names.push_back(name);
  return names;
}

void check_shape(Context& ctx, const std::string& pointer,
                 const std::vector<std::string_view>& present, const Shape& shape) {
  if (shape.kind == ShapeKind::disk) check_disk(ctx, pointer, shape);
  if (shape.kind == ShapeKind::mesh) check_mesh(ctx, pointer, present, shape);
  if (shape.kind == ShapeKind::model && !contains(present, "model"))
    ctx.report(child(pointer, "model"), "missing_field",
               "expected model (required for a model): the id POST /v1/models answered, got nothing");
}

// The upper 3x3 must be invertible, or normals have no inverse transpose. The
// test is relative (Hadamard: |det| <= the product of the column lengths), so
// it does not depend on the matrix's scale.
bool invertible_3x3(const double* m) {
  const glm::dmat3 upper(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]);
  const double bound = glm::length(upper[0]) * glm::length(upper[1]) * glm::length(upper[2]);
  return bound > 0 && std::abs(glm::determinant(upper)) > 1e-12 * bound;
}

template <class J>
bool read_step_values(Context& ctx, const std::string& pointer, const TransformStepSpec& spec,
                      const J& value, TransformStep& step) {
  double* v = step.values.data();
  if (spec.kind == TransformStep::Kind::scale && value.is_number()) {
    const FieldSpec any_number{};
    if (!read_value(ctx, pointer, any_number, value, v[0])) return false;
    v[1] = v[2] = v[0];
  } else if (!read_numbers(ctx, pointer, value, static_cast<std::size_t>(spec.length), v)) {
    return false;
  }
  const auto bad = [&](std::string_view code, std::string_view expected) {
    ctx.report(pointer, code, "expected " + std::string(expected) + ", got " + describe(value));
    return false;
  };
  if (spec.kind == TransformStep::Kind::rotate && v[1] == 0 && v[2] == 0 && v[3] == 0)
    return bad("zero_vector", "a non-zero axis in [angleDegrees, x, y, z]");
  if (spec.kind == TransformStep::Kind::scale && (v[0] == 0 || v[1] == 0 || v[2] == 0))
    return bad("singular_matrix", "non-zero scale factors (a zero scale leaves normals undefined)");
  if (spec.kind == TransformStep::Kind::matrix && !invertible_3x3(v))
    return bad("singular_matrix", "an invertible upper 3x3 (normals need its inverse)");
  return true;
}

template <class J>
std::optional<TransformStep> read_step(Context& ctx, const std::string& pointer, const J& value) {
  if (!expect_object(ctx, pointer, value)) return std::nullopt;
  std::vector<std::string_view> names;
  for (const TransformStepSpec& spec : transform_step_specs()) names.push_back(spec.name);
  const TransformStepSpec* found = nullptr;
  bool ok = value.size() == 1;
  for (const auto& item : value.items()) {
    for (const TransformStepSpec& spec : transform_step_specs())
      if (spec.name == item.key()) found = &spec;
    if (!contains(names, item.key())) {
      report_unknown_field(ctx, child(pointer, item.key()), item.key(), names);
      ok = false;
    }
  }
  if (value.size() != 1) {
    ctx.report(pointer, "invalid_value",
               "expected exactly one of \"translate\", \"rotate\", \"scale\", \"matrix\", got " +
                   std::to_string(value.size()) + " keys: " + describe(value));
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  TransformStep step;
  step.kind = found->kind;
  if (!read_step_values(ctx, child(pointer, found->name), *found, value[std::string(found->name)],
                        step))
    return std::nullopt;
  return step;
}

template <class J>
std::vector<TransformStep> read_transform(Context& ctx, const std::string& pointer,
                                          const J& value) {
  std::vector<TransformStep> steps;
  if (!expect_array(ctx, pointer, value)) return steps;
  for (std::size_t i = 0; i < value.size(); ++i)
    if (auto step = read_step(ctx, child(pointer, i), value[i])) steps.push_back(*step);
  return steps;
}

template <class J>
struct ObjectReader {
  Context& ctx;
  const std::string& pointer;
  const ObjectDefaults& defaults;
  Object object;
  std::optional<Material> back;

  void read_common(const Field<Object>& field, const J& item, const std::string& item_pointer) {
    const std::string_view name = field.spec.name;
    if (name == "shape") read_shape_kind(ctx, item_pointer, item);  // reports a bad kind
    if (name == "transform") object.transform = read_transform(ctx, item_pointer, item);
    if (name == "material") object.material = read_material_ref(ctx, item_pointer, item, defaults);
    if (name == "backMaterial") back = read_material_ref(ctx, item_pointer, item, defaults);
    if (!field.spec.custom) read_member(ctx, item_pointer, field, item, object);
  }

  // Keys are the common fields and the parameters of the object's shape kind;
  // without a valid kind, shape parameters cannot be checked and are passed over.
  std::vector<std::string_view> read(const J& value, std::optional<ShapeKind> kind) {
    std::vector<std::string_view> present;
    const auto parameters = kind ? shape_fields(*kind) : std::span<const Field<Shape>>{};
    for (const auto& item : value.items()) {
      const std::string item_pointer = child(pointer, item.key());
      if (const Field<Object>* field = find_field(object_fields(), item.key())) {
        present.push_back(field->spec.name);
        read_common(*field, item.value(), item_pointer);
      } else if (const Field<Shape>* parameter = find_field(parameters, item.key())) {
        present.push_back(parameter->spec.name);
        if (parameter->spec.custom)  // the model's id, the one custom shape parameter
          read_model_id(ctx, item_pointer, item.value(), object.shape);
        else
          read_member(ctx, item_pointer, *parameter, item.value(), object.shape);
      } else if (kind || !is_any_shape_parameter(item.key())) {
        report_unknown_field(ctx, item_pointer, item.key(), object_keys(kind));
      }
    }
    return present;
  }
};

// An object that asks for detail "auto" itself and also gives a parameter
// auto chooses contradicts itself: said, not silently ignored. (Under a
// scene-wide "auto" the scene's switch chooses them; "fixed" exempts one.)
template <class J>
void check_auto_parameters(Context& ctx, const std::string& pointer,
                           const std::vector<std::string_view>& present, const J& value,
                           ShapeKind kind) {
  for (const std::string_view name : auto_parameters(kind)) {
    if (!contains(present, name)) continue;
    ctx.report(child(pointer, name), "conflicts_with_detail",
               "expected no " + std::string(name) + " on an object whose detail is \"auto\" (auto " +
                   "chooses it; remove it, or set " + pointer + "/detail to \"fixed\"), got " +
                   describe(value.at(std::string(name))));
  }
}

template <class J>
Object read_object(Context& ctx, const std::string& pointer, const J& value,
                   const ObjectDefaults& defaults) {
  ObjectReader<J> reader{ctx, pointer, defaults, {}, std::nullopt};
  Object& object = reader.object;
  object.shade_model = defaults.shade_model;
  if (!expect_object(ctx, pointer, value)) return object;
  const std::optional<ShapeKind> kind = peek_shape_kind(value);
  if (kind) object.shape = default_shape(*kind);
  const std::size_t before = ctx.count();
  const auto present = reader.read(value, kind);
  object.back_material = reader.back.value_or(object.material);
  if (!contains(present, "shape"))
    ctx.report(child(pointer, "shape"), "missing_field",
               "expected a shape (required), one of " + shape_names() + ", got nothing");
  else if (kind && ctx.count() == before)
    check_shape(ctx, pointer, present, object.shape);
  if (kind && object.detail == ObjectDetail::automatic) check_auto_parameters(ctx, pointer, present, value, *kind);
  return object;
}

}  // namespace

template <class J>
std::map<std::string, Material> read_materials(Context& ctx, const std::string& pointer,
                                               const J& value) {
  std::map<std::string, Material> materials;
  if (!expect_object(ctx, pointer, value)) return materials;
  for (const auto& item : value.items())
    materials[item.key()] = read_material(ctx, child(pointer, item.key()), item.value());
  return materials;
}

template <class J>
std::vector<Object> read_objects(Context& ctx, const std::string& pointer, const J& value,
                                 const ObjectDefaults& defaults) {
  std::vector<Object> objects;
  if (!expect_array(ctx, pointer, value)) return objects;
  // Past the limit the rest is not read at all: its cost stays bounded.
  const std::size_t limit = static_cast<std::size_t>(std::max<std::int64_t>(0, ctx.limits().max_objects));
  if (value.size() > limit)
    ctx.report(pointer, "too_many_objects",
               "expected at most " + std::to_string(limit) + " objects (this server's limit), got " +
                   std::to_string(value.size()));
  for (std::size_t i = 0; i < value.size() && i < limit; ++i)
    objects.push_back(read_object(ctx, child(pointer, i), value[i], defaults));
  return objects;
}

template std::map<std::string, Material> read_materials(Context&, const std::string&,
                                                        const nlohmann::json&);
template std::map<std::string, Material> read_materials(Context&, const std::string&,
                                                        const nlohmann::ordered_json&);
template std::vector<Object> read_objects(Context&, const std::string&, const nlohmann::json&,
                                          const ObjectDefaults&);
template std::vector<Object> read_objects(Context&, const std::string&,
                                          const nlohmann::ordered_json&, const ObjectDefaults&);

}  // namespace glint::parsing
