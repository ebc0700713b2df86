#include "server/openapi.h"

#include "api/parse.h"
#include "api/presets.h"
#include "api/schema.h"
#include "renderer/explain.h"
#include "server/explain_json.h"
#include "renderer/model_store.h"
#include "server/version.h"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

Json ref(const char* name) { return {{"$ref", std::string("#/components/schemas/") + name}}; }
Json response_ref(const char* name) { return {{"$ref", std::string("#/components/responses/") + name}}; }

Json problem_response(const char* description) {
  return {{"description", description}, {"content", {{"application/problem+json", {{"schema", ref("Problem")}}}}}};
}

Json timing_headers() {
  return {{"Server-Timing", {{"description", "parse, queue, render, readback, encode and total durations in ms"},
                             {"schema", {{"type", "string"}}}}},
          {"X-Request-Id", {{"description", "the request's id (the client's own X-Request-Id if it sent one)"},
                            {"schema", {{"type", "string"}}}}}};
}

Json json_response(const char* description, Json schema, Json example = nullptr) {
  Json media = {{"schema", std::move(schema)}};
  if (!example.is_null()) media["example"] = std::move(example);
  return {{"description", description},
          {"headers", timing_headers()},
          {"content", {{"application/json", std::move(media)}}}};
}

// The examples: every operation's request (tests/server/openapi_examples_test
// sends each to a real server and expects a 2xx), small enough to be quick.
Json example_scene(double shininess = 40) {
  Json scene = Json::parse(R"({"width": 128, "height": 96, "lights": [{"position": [1, 2, 3, 0], "specular": 1}],
    "objects": [{"shape": "sphere", "material": {"color": [0.8, 0.3, 0.2], "specular": 1}}]})");
  scene["objects"][0]["material"]["shininess"] = shininess;
  return scene;
}

Json example(const char* summary, Json value) { return {{"summary", summary}, {"value", std::move(value)}}; }

Json scene_examples() {
  Json phong = example_scene();
  phong["shadeModel"] = "phong";
  phong["format"] = "exr";
  return {{"sphere", example("A lit sphere, 128x96 PNG", example_scene())},
          {"phongExr", example("The same, shaded per pixel, as a float EXR", phong)}};
}

Json compare_examples() {
  return {{"reference", example("GL against the reference renderer", {{"a", example_scene()}, {"b", "reference"}})},
          {"heatmap", example("Two shininesses, with the heat map",
                              {{"a", example_scene(40)}, {"b", example_scene(10)}, {"heatmap", true}})}};
}

// Representative numbers (of the "heatmap" request, heat map left out).
Json comparison_example() {
  return Json::parse(R"({"width": 128, "height": 96, "maxError": 96, "meanError": 1.9, "rmse": 7.4, "psnr": 30.7,
    "fractionOver1": 0.08, "fractionOver2": 0.07, "fractionOver8": 0.05,
    "worstPixel": {"x": 70, "y": 37, "a": [255, 210, 190, 255], "b": [204, 114, 81, 255]},
    "a": {"triangles": 960}, "b": {"triangles": 960}})");
}

// POST /v1/explain: the example sphere's pixel (70, 40), on the highlight's edge.
Json explain_request_example() { return {{"scene", example_scene()}, {"x", 70}, {"y", 40}}; }

// The answer's example is computed by the code that answers (without the GL
// image's part, which needs a render worker): it cannot drift from it.
Json explain_answer_example() {
  const Json request = explain_request_example();
  const ParseResult parsed = parse_scene(nlohmann::json::parse(request["scene"].dump()));
  if (!parsed.ok()) return nullptr;
  return explain_json(*parsed.scene, explain_pixel(*parsed.scene, request["x"], request["y"]), std::nullopt);
}

Json image_responses() {
  Json image_headers = timing_headers();
  image_headers["ETag"] = {{"description", "strong; from the canonical scene, so equivalent scenes share it"},
                           {"schema", {{"type", "string"}}}};
  return {{"200", {{"description", "the rendered image"},
                   {"headers", image_headers},
                   {"content", {{"image/png", {{"schema", {{"type", "string"}, {"contentMediaType", "image/png"}}}}},
                                {"image/x-exr", {{"schema", {{"type", "string"}, {"contentMediaType", "image/x-exr"}}}}}}}}},
          {"304", {{"description", "If-None-Match matched the image's ETag"}, {"headers", timing_headers()}}},
          {"400", problem_response("malformed JSON (with line and column), or no scene given")},
          {"413", problem_response("the body is over --max-body")},
          {"415", problem_response("the body is not application/json")},
          {"422", problem_response("the scene breaks the contract; `errors` lists every problem")},
          {"500", problem_response("an internal fault, such as a render worker crash")},
          {"503", response_ref("Unavailable")}};
}

// The upload example: a one-triangle glTF 2 with its buffer embedded as a
// data: URI, a JSON document, so that the example test can post it as it
// posts every JSON example (sniffed as glTF by its first byte).
Json example_gltf() {
  return Json::parse(R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]})");
}

// The id the example gets: the SHA-256 of the bytes the example test posts
// (its compact dump, keys sorted).
std::string example_model_bytes() { return nlohmann::json::parse(example_gltf().dump()).dump(); }
std::string example_model_id() { return ModelStore::id_of(example_model_bytes()); }

Json model_info_example() {
  return {{"id", example_model_id()}, {"format", "gltf"}, {"vertices", 3}, {"triangles", 1},
          {"bounds", {{"min", {0, 0, 0}}, {"max", {1, 1, 0}}}}, {"fileBytes", example_model_bytes().size()}};
}

void model_paths(Json& paths) {
  Json binary = {{"schema", {{"type", "string"}, {"contentMediaType", "application/octet-stream"}}}};
  Json info_schema = ref("ModelInfo");
  Json id_parameter = {{"name", "id"}, {"in", "path"}, {"required", true}, {"schema", {{"type", "string"}}},
                       {"description", "sha256:<64 hex> of the file's bytes"}, {"example", example_model_id()}};
  paths["/v1/models"] = {
      {"post",
       {{"operationId", "uploadModel"},
        {"summary", "Store a model file (OBJ, PLY, STL, OFF, glTF 2 .gltf/.glb) by its content"},
        {"description", "The body is the file. Its format comes from ?format=, else a model Content-Type "
                        "(model/obj, model/stl, model/gltf+json, model/gltf-binary, ...), else ?filename='s "
                        "ending, else its first bytes. A worker imports it (never the HTTP process); its "
                        "materials are ignored. A scene then names it: {\"shape\": \"model\", \"model\": id}."},
        {"parameters", {{{"name", "format"}, {"in", "query"}, {"required", false},
                         {"schema", {{"type", "string"}, {"enum", {"obj", "ply", "stl", "off", "gltf", "glb"}}}}},
                        {{"name", "filename"}, {"in", "query"}, {"required", false},
                         {"description", "the file's name; its ending names the format"},
                         {"schema", {{"type", "string"}}}}}},
        {"requestBody", {{"required", true},
                         {"content", {{"model/gltf+json", {{"schema", {{"type", "object"}}},
                                                           {"examples", {{"triangle", example("A one-triangle glTF 2, buffer embedded", example_gltf())}}}}},
                                      {"application/octet-stream", binary}}}}},
        {"responses",
         {{"200", json_response("these bytes were already stored: the same id", info_schema, model_info_example())},
          {"201", json_response("stored", info_schema, model_info_example())},
          {"400", problem_response("an empty or unreadable body")},
          {"413", problem_response("model_too_large: the file is over --max-model-bytes")},
          {"422", problem_response("unsupported_format, invalid_model, no_triangles, too_many_vertices, "
                                   "too_many_triangles (over --max-triangles), import_memory_exceeded (over "
                                   "--max-import-memory), import_crashed")},
          {"503", response_ref("Unavailable")}}}}},
      {"get", {{"operationId", "listModels"},
               {"summary", "The stored models, most recently used first"},
               {"responses", {{"200", json_response("the models and the store's bytes", {{"type", "object"}},
                                                    {{"models", Json::array({model_info_example()})},
                                                     {"storeBytes", 1200}, {"maxStoreBytes", 1073741824}})}}}}}};
  paths["/v1/models/{id}"] = {
      {"get", {{"operationId", "getModel"},
               {"summary", "A stored model's description"},
               {"parameters", {id_parameter}},
               {"responses", {{"200", json_response("the model", info_schema, model_info_example())},
                              {"404", problem_response("unknown_model")}}}}},
      {"delete", {{"operationId", "deleteModel"},
                  {"summary", "Remove a stored model (scenes naming it then answer 422 unknown_model)"},
                  {"parameters", {id_parameter}},
                  {"responses", {{"204", {{"description", "removed"}}}, {"404", problem_response("unknown_model")}}}}}};
}

Json get_operation(const char* id, const char* summary, Json responses) {
  return {{"get", {{"operationId", id}, {"summary", summary}, {"responses", std::move(responses)}}}};
}

Json paths() {
  Json if_none_match = {{"name", "If-None-Match"}, {"in", "header"}, {"schema", {{"type", "string"}}}};
  Json paths;
  paths["/v1/render"] = {
      {"post", {{"operationId", "renderScene"},
                {"summary", "Render a scene"},
                {"parameters", {if_none_match}},
                {"requestBody", {{"required", true},
                                 {"content", {{"application/json", {{"schema", ref("Scene")}, {"examples", scene_examples()}}}}}}},
                {"responses", image_responses()}}},
      {"get", {{"operationId", "renderSceneQuery"},
               {"summary", "Render a scene given in the query string (for <img src> and bare curl)"},
               {"description", "Exactly one of scene and preset; width and height override the scene's."},
               {"parameters", {{{"name", "scene"}, {"in", "query"}, {"required", false},
                                {"description", "the scene JSON, URL-encoded"},
                                {"content", {{"application/json", {{"schema", ref("Scene")}, {"examples", scene_examples()}}}}}},
                               {{"name", "preset"}, {"in", "query"}, {"required", false},
                                {"description", "a preset's name (GET /v1/presets lists them)"},
                                {"schema", {{"type", "string"}}}},
                               {{"name", "width"}, {"in", "query"}, {"required", false},
                                {"description", "overrides the scene's width"}, {"schema", {{"type", "integer"}}}},
                               {{"name", "height"}, {"in", "query"}, {"required", false},
                                {"description", "overrides the scene's height"}, {"schema", {{"type", "integer"}}}},
                               if_none_match}},
               {"responses", image_responses()}}}};
  paths["/v1/compare"] = {
      {"post",
       {{"operationId", "compareScenes"},
        {"summary", "Render two scenes (or a scene and its reference rendering) and measure their difference"},
        {"description",
         "Both scenes are validated, rendered (or found in the cache) and compared as they are decoded; the "
         "metrics are in 8-bit units (one level is 1/255) over R, G and B (alpha never counts), as OpenImageIO's "
         "idiff and the web page report them. \"b\": \"reference\" means scene a with \"renderer\": "
         "\"reference\". Both must have one size; their formats may differ (compared as floats then)."},
        {"requestBody", {{"required", true},
                         {"content", {{"application/json", {{"schema", ref("CompareRequest")},
                                                            {"examples", compare_examples()}}}}}}},
        {"responses",
         {{"200", json_response("the metrics (and the heat map when asked for)", ref("Comparison"),
                                comparison_example())},
          {"400", problem_response("malformed JSON (with line and column)")},
          {"413", problem_response("the body is over --max-body")},
          {"415", problem_response("the body is not application/json")},
          {"422", problem_response("invalid_scene: a scene breaks the contract (pointers under /a and /b) or "
                                   "a member is missing, unknown or of the wrong type, each problem worded as "
                                   "a scene's; size_mismatch: the sizes differ (pointer /b/width or "
                                   "/b/height)")},
          {"500", problem_response("an internal fault, such as a render worker crash")},
          {"503", response_ref("Unavailable")}}}}}};
  paths["/v1/explain"] = {
      {"post",
       {{"operationId", "explainPixel"},
        {"summary", "Every term of the lighting equation at one pixel, and the GL image's value there"},
        {"description",
         "x, y: the pixel, 0,0 at the top left (as in the image). The ray through the pixel centre is traced by "
         "the reference renderer in double precision: what it hits (object, face), the eye-space point, normal "
         "and viewer vector, the emission and global ambient, and per enabled light its L, distance, "
         "attenuation, spot factor, n·L, half vector (or r), the specular gate and its ambient, diffuse and "
         "specular RGB; the sum before and after clamping. `gl`: the tessellated triangle GL draws there, its "
         "vertices lit as the vertex shader lights them, and the colour the shade model predicts from them. "
         "`image`: the 8-bit value of the scene's GL image (rendered as /v1/render would, 8-bit PNG, through "
         "the worker pool or the cache) and `difference` explained. With `terms` only those are drawn and "
         "reported. docs/EXPLAIN.md."},
        {"requestBody", {{"required", true},
                         {"content", {{"application/json", {{"schema", ref("ExplainRequest")},
                                                            {"example", explain_request_example()}}}}}}},
        {"responses",
         {{"200", json_response("the breakdown", {{"type", "object"}}, explain_answer_example())},
          {"400", problem_response("malformed JSON (with line and column)")},
          {"413", problem_response("the body is over --max-body")},
          {"415", problem_response("the body is not application/json")},
          {"422", problem_response("invalid_scene: the scene breaks the contract (pointers under /scene), x or y "
                                   "missing, not an integer, or outside the image (out_of_range at /x or /y); "
                                   "reference_too_costly: the explanation itself (a ray, the triangle objects' "
                                   "bounding volumes) over --max-reference-cost")},
          {"500", problem_response("an internal fault, such as a render worker crash")},
          {"503", response_ref("Unavailable")}}}}}};
  paths["/v1/presets"] = get_operation(
      "listPresets", "The built-in scenes",
      {{"200", json_response("name, title and description of each preset", {{"type", "array"}, {"items", ref("PresetInfo")}})}});
  paths["/v1/presets/{name}"] = get_operation(
      "getPreset", "A preset's scene JSON",
      {{"200", json_response("the scene", ref("Scene"))}, {"404", problem_response("no preset of that name")}});
  paths["/v1/presets/{name}"]["get"]["parameters"] = {{{"name", "name"},
                                                       {"in", "path"},
                                                       {"required", true},
                                                       {"schema", {{"type", "string"}}},
                                                       {"example", list_presets().front().name}}};
  paths["/v1/info"] = get_operation(
      "getInfo", "EGL platform, GL strings and the limits in force",
      {{"200", json_response("as `glint info --json`, plus the server's settings", {{"type", "object"}})}});
  paths["/healthz"] = get_operation("health", "The process is alive",
                                    {{"200", json_response("alive", {{"type", "object"}}, {{"status", "ok"}})}});
  paths["/readyz"] = get_operation("ready", "Every render worker is up",
                                   {{"200", json_response("ready", {{"type", "object"}},
                                                          {{"status", "ready"}, {"workers", 2}, {"workersReady", 2}})},
                                    {"503", response_ref("Unavailable")}});
  paths["/metrics"] = get_operation(
      "metrics", "Prometheus text format",
      {{"200", {{"description", "counters, gauges and latency histograms"},
                {"content", {{"text/plain", {{"schema", {{"type", "string"}}}}}}}}}});
  paths["/openapi.json"] = get_operation("openapi", "This document",
                                         {{"200", json_response("OpenAPI 3.1", {{"type", "object"}})}});
  model_paths(paths);
  return paths;
}

void compare_schemas(Json& schemas) {
  Json number = {{"type", "number"}};
  Json rgba = {{"type", "array"}, {"items", number}, {"minItems", 4}, {"maxItems", 4},
               {"description", "RGBA in 8-bit units"}};
  schemas["CompareRequest"] = {
      {"type", "object"},
      {"required", {"a", "b"}},
      {"additionalProperties", false},
      {"properties",
       {{"a", ref("Scene")},
        {"b", {{"oneOf", {ref("Scene"), {{"const", "reference"}, {"description", "a, rendered by the reference renderer"}}}}}},
        {"heatmap", {{"type", "boolean"}, {"default", false},
                     {"description", "add `heatmap`: a base64 PNG of each pixel's largest R, G or B error"}}}}}};
  auto described = [&](const char* text) {
    Json schema = number;
    schema["description"] = text;
    return schema;
  };
  schemas["Comparison"] = {
      {"type", "object"},
      {"required", {"width", "height", "maxError", "meanError", "rmse", "psnr", "fractionOver1", "fractionOver2",
                    "fractionOver8", "worstPixel"}},
      {"properties",
       {{"width", {{"type", "integer"}}},
        {"height", {{"type", "integer"}}},
        {"maxError", described("largest absolute difference of R, G or B of any pixel")},
        {"meanError", described("mean absolute difference over R, G and B of every pixel")},
        {"rmse", described("root mean square difference over the same")},
        {"psnr", {{"type", {"number", "null"}}, {"description", "20 log10(255 / rmse) in dB; null when identical"}}},
        {"fractionOver1", described("fraction of pixels whose largest R, G or B error exceeds 1 level")},
        {"fractionOver2", described("... exceeds 2 levels")},
        {"fractionOver8", described("... exceeds 8 levels")},
        {"worstPixel",
         {{"type", {"object", "null"}},
          {"description", "the first pixel (row by row, top row y = 0) holding maxError, its RGBA values "
                          "(alpha shown, not compared); null when identical"},
          {"properties", {{"x", {{"type", "integer"}}}, {"y", {{"type", "integer"}}}, {"a", rgba}, {"b", rgba}}}}},
        {"a", {{"type", "object"}, {"properties", {{"triangles", {{"type", "integer"}}}}}}},
        {"b", {{"type", "object"}, {"properties", {{"triangles", {{"type", "integer"}}}}}}},
        {"heatmap", {{"type", "string"}, {"contentEncoding", "base64"}, {"contentMediaType", "image/png"},
                     {"description", "only with heatmap: true. An 8-bit RGB PNG: each pixel's largest R, G or B "
                                     "error through the inferno colour map: 0 black, 16 levels and more yellow, "
                                     "linear between"}}}}}};
}

Json problem_schema() {
  Json error = {{"type", "object"},
                {"required", {"pointer", "code", "message"}},
                {"properties", {{"pointer", {{"type", "string"}, {"description", "JSON Pointer (RFC 6901) of the field"}}},
                                {"code", {{"type", "string"}}},
                                {"message", {{"type", "string"}}}}}};
  return {{"type", "object"},
          {"description", "RFC 9457 problem details"},
          {"required", {"type", "title", "status", "detail", "errors"}},
          {"properties", {{"type", {{"type", "string"}, {"format", "uri"}}},
                          {"title", {{"type", "string"}}},
                          {"status", {{"type", "integer"}}},
                          {"detail", {{"type", "string"}}},
                          {"instance", {{"type", "string"}}},
                          {"code", {{"type", "string"}, {"description", "stable snake_case error code"}}},
                          {"requestId", {{"type", "string"}}},
                          {"line", {{"type", "integer"}, {"description", "malformed_json: line of the error"}}},
                          {"column", {{"type", "integer"}, {"description", "malformed_json: column of the error"}}},
                          {"retryAfter", {{"type", "integer"}, {"description", "seconds, as the Retry-After header"}}},
                          {"errors", {{"type", "array"}, {"items", error}}}}}};
}

}  // namespace

Json openapi_document(const Limits& limits, std::int64_t max_body) {
  Json document;
  document["openapi"] = "3.1.0";
  document["info"] = {{"title", "glint"},
                      {"version", kVersion},
                      {"description", "Headless OpenGL fixed-function lighting, rendered over HTTP. Request bodies "
                                      "up to " + std::to_string(max_body) + " bytes."}};
  document["jsonSchemaDialect"] = "https://json-schema.org/draft/2020-12/schema";
  document["paths"] = paths();
  document["components"]["schemas"]["Scene"] = Json::parse(scene_json_schema(limits).dump());
  document["components"]["schemas"]["Problem"] = problem_schema();
  compare_schemas(document["components"]["schemas"]);
  document["components"]["schemas"]["ExplainRequest"] = {
      {"type", "object"},
      {"required", {"scene", "x", "y"}},
      {"additionalProperties", false},
      {"properties",
       {{"scene", ref("Scene")},
        {"x", {{"type", "integer"}, {"minimum", 0}, {"description", "column, 0 at the left; below the scene's width"}}},
        {"y", {{"type", "integer"}, {"minimum", 0}, {"description", "row, 0 at the top; below the scene's height"}}}}}};
  document["components"]["schemas"]["PresetInfo"] = {
      {"type", "object"},
      {"properties", {{"name", {{"type", "string"}}}, {"title", {{"type", "string"}}},
                      {"description", {{"type", "string"}}}, {"href", {{"type", "string"}}}}}};
  document["components"]["schemas"]["ModelInfo"] = {
      {"type", "object"},
      {"required", {"id", "format", "vertices", "triangles", "bounds"}},
      {"properties", {{"id", {{"type", "string"}, {"description", "sha256:<64 hex> of the file's bytes"}}},
                      {"format", {{"type", "string"}}},
                      {"vertices", {{"type", "integer"}}},
                      {"triangles", {{"type", "integer"}}},
                      {"bounds", {{"type", "object"}, {"description", "min and max corners, the file's coordinates"}}},
                      {"fileBytes", {{"type", "integer"}}}}}};
  document["components"]["responses"]["Unavailable"] = {
      {"description", "the render queue is full, a deadline passed, or workers are not ready"},
      {"headers", {{"Retry-After", {{"schema", {{"type", "integer"}}}}}}},
      {"content", {{"application/problem+json", {{"schema", ref("Problem")}}}}}};
  return document;
}

}  // namespace glint
