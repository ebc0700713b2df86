// The scene contract as data: one table of FieldSpecs per JSON object kind,
// each bound to the Scene model's member it fills. The validator
// (api/parse*.cpp), the canonical writer (api/canonical.cpp), the JSON Schema
// and the web page's parameter table (below) all read these tables, so a
// field's name, type, range, enum values and default cannot drift between
// them. Defaults are not stored here: they are read from the model's own
// default state (Scene{}, default_light(i), default_shape(kind), Material{}).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "api/limits.h"
#include "api/scene.h"

namespace glint {

enum class ValueType {
  boolean,
  integer,
  number,
  string,        // one of FieldSpec::enum_values
  color,         // [r,g,b], [r,g,b,a] or a gray number
  vec3,          // exactly 3 numbers
  vec4,          // exactly 4 numbers
  int_pair,      // exactly 2 integers
  number_array,  // any count of numbers (mesh positions, normals)
  index_array,   // any count of integers in [0, 2^32) (mesh indices)
  object,        // nested: camera, lightModel, a shape, a material
  array,         // nested: lights, objects, transform
  map,           // nested: materials (name -> material)
};

// A maximum that is the server's limit rather than a constant.
enum class LimitRef { none, max_width, max_height, max_samples };

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct FieldSpec {
  std::string_view name{};  // the JSON key, the contract's
  ValueType type = ValueType::number;
  std::string_view gl_name{};  // "GL_SPOT_CUTOFF"; "" where GL has none
  std::string_view description{};
  double min = -kUnbounded;
  bool min_exclusive = false;
  double max = kUnbounded;
  bool max_exclusive = false;
  LimitRef max_limit = LimitRef::none;  // overrides max with a Limits member
  bool or_180 = false;                  // exactly 180 is also allowed (spotCutoff)
  bool power_of_two = false;            // samples: 1, 2, 4, 8, ...
  std::span<const std::string_view> enum_values = {};
  bool custom = false;  // parsed and written by hand: nested values and shorthands
  // The canonical form writes the field only where it differs from the
  // default: fields added after version 1 was published, so that the
  // canonical text (and ETag) of every scene that does not use them is
  // what it was before they existed.
  bool canonical_omits_default = false;
};

// Which member of T a field fills; monostate for custom fields.
template <class T>
using Member =
    std::variant<std::monostate, bool T::*, int T::*, double T::*, glm::dvec3 T::*, glm::dvec4 T::*,
                 std::array<int, 2> T::*, std::vector<double> T::*, std::vector<std::uint32_t> T::*,
                 ShadeModel T::*, Projection T::*, ColorControl T::*, SpecularTerm T::*,
                 ImageFormat T::*, LightSpace T::*, RendererKind T::*, Detail T::*,
                 ObjectDetail T::*, FrontFace T::*>;

template <class T>
struct Field {
  FieldSpec spec;
  Member<T> member{};
};

// The JSON names of an enum's values, in the enum's declaration order.
template <class E>
std::span<const std::string_view> enum_names();

// Every key each JSON object accepts, in the order canonical_json writes them.
std::span<const Field<Scene>> scene_fields();
std::span<const Field<Camera>> camera_fields();
std::span<const Field<LightModel>> light_model_fields();
std::span<const Field<Light>> light_fields();
std::span<const Field<Material>> material_fields();
std::span<const Field<Object>> object_fields();
// The parameters of the kind, with their ranges: keys of the object beside "shape".
std::span<const Field<Shape>> shape_fields(ShapeKind kind);

struct ShapeSpec {
  ShapeKind kind;
  std::string_view like;  // "glutSolidSphere"
};
std::span<const ShapeSpec> shape_specs();  // in enum order

struct TransformStepSpec {
  TransformStep::Kind kind;
  std::string_view name;  // the step's one key: "translate"
  int length;             // numbers in its array
  std::string_view gl_name;
  std::string_view description;
};
std::span<const TransformStepSpec> transform_step_specs();  // in enum order

// The effective maximum of a field under the server's limits.
double field_max(const FieldSpec& spec, const Limits& limits);

// JSON Schema 2020-12 of a scene (for the OpenAPI 3.1 document), generated
// from the tables above: every object has additionalProperties false, every
// leaf its type, range, enum, default, description and "x-glName".
nlohmann::json scene_json_schema(const Limits& limits = {});

// A flat list for the web page, one entry per parameter:
// {pointer: "/lights/*/spotCutoff", glName, type, default, min, max,
//  exclusiveMin, exclusiveMax, enum, description}, plus "shapeType" on shape
// parameters (their defaults and ranges depend on the kind) and
// "defaultOthers" where lights 1-7 default differently from light 0 (whose
// default "default" gives).
nlohmann::json parameter_table(const Limits& limits = {});

}  // namespace glint
