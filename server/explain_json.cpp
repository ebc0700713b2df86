#include "server/explain_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "api/schema.h"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

// Numbers to 1e-9, so the answer reads as numbers, not as double noise.
double tidy(double v) {
  if (!std::isfinite(v)) return v;
  const double r = std::round(v * 1e9) / 1e9;
  return r == 0 ? 0.0 : r;
}
Json vec(const glm::dvec3& v) { return Json::array({tidy(v.x), tidy(v.y), tidy(v.z)}); }
Json vec(const glm::dvec4& v) { return Json::array({tidy(v.x), tidy(v.y), tidy(v.z), tidy(v.w)}); }
Json levels(const glm::dvec4& c) {
  return Json::array({to_8bit(c.r), to_8bit(c.g), to_8bit(c.b), to_8bit(c.a)});
}
Json term(const glm::dvec3& rgb, const char* gl) { return Json{{"rgb", vec(rgb)}, {"gl", gl}}; }

template <class E>
std::string name_of(E value) {
  return std::string(enum_names<E>()[static_cast<std::size_t>(value)]);
}

std::string shape_name(ShapeKind kind) { return name_of(kind); }

// Largest |a - b| over R, G and B, in 8-bit levels.
int max_level_difference(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}
std::array<int, 4> as_levels(const glm::dvec4& c) {
  return {to_8bit(c.r), to_8bit(c.g), to_8bit(c.b), to_8bit(c.a)};
}
Json array_json(const std::array<int, 4>& a) { return Json::array({a[0], a[1], a[2], a[3]}); }

Json light_json(const Scene& scene, int light_index, const LightTermReport& r,
                SpecularTerm specular_term) {
  const Light& light = scene.lights[static_cast<std::size_t>(light_index)];
  Json out;
  out["light"] = light_index;
  out["gl"] = "GL_LIGHT" + std::to_string(light_index);
  out["type"] = r.spot ? "spot" : r.positional ? "point" : "directional";
  out["L"] = vec(r.light_dir);
  if (r.positional) {
    out["distance"] = tidy(r.distance);
    out["attenuation"] = tidy(r.attenuation);
  } else {
    out["distance"] = nullptr;
    out["attenuation"] = 1;
  }
  if (r.spot) {
    out["spot"] = {{"cosAngle", tidy(r.spot_cos)},
                   {"angleDeg", tidy(std::acos(std::clamp(r.spot_cos, -1.0, 1.0)) * 180 / M_PI)},
                   {"cutoffDeg", light.spot_cutoff_deg},
                   {"exponent", light.spot_exponent},
                   {"excluded", r.spot_excluded},
                   {"factor", tidy(r.spot_factor)}};
  } else {
    out["spot"] = nullptr;
  }
  out["nDotL"] = tidy(r.n_dot_l);
  out["gate"] = r.gate;
  const bool reflection = specular_term == SpecularTerm::reflection;
  out[reflection ? "reflection" : "halfVector"] = r.gate ? vec(r.half_vector) : Json(nullptr);
  out[reflection ? "rDotV" : "nDotH"] = r.gate ? Json(tidy(r.n_dot_h)) : Json(nullptr);
  out["specularPower"] = tidy(r.specular_power);
  out["ambient"] = term(r.ambient, "att·spot·GL_AMBIENT(material)·GL_AMBIENT(light)");
  out["diffuse"] = term(r.diffuse, "att·spot·max(n·L,0)·GL_DIFFUSE(material)·GL_DIFFUSE(light)");
  out["specular"] = term(r.specular, reflection ? "att·spot·f·max(r·v,0)^GL_SHININESS·GL_SPECULAR(material)·GL_SPECULAR(light)"
                                                : "att·spot·f·max(n·h,0)^GL_SHININESS·GL_SPECULAR(material)·GL_SPECULAR(light)");
  out["total"] = vec(r.ambient + r.diffuse + r.specular);
  return out;
}

}  // namespace

Scene gl_scene_for_explain(const Scene& scene) {
  Scene gl = scene;
  gl.renderer = RendererKind::gl;
  gl.format = ImageFormat::png;
  return gl;
}

Json explain_json(const Scene& scene, const PixelExplanation& e,
                  const std::optional<std::array<int, 4>>& image_pixel) {
  const ReferenceSample& s = e.sample;
  Json out;
  out["x"] = e.x;
  out["y"] = e.y;
  if (!scene.terms.empty()) out["terms"] = scene.terms;
  out["hit"] = s.hit;
  out["ray"] = {{"origin", vec(s.ray_origin)}, {"direction", vec(s.ray_direction)}};
  const std::array<int, 4> reference8 = as_levels(s.color);
  if (!s.hit) {
    out["background"] = vec(s.color);
    out["reference"] = {{"color", vec(s.color)}, {"rgba8", array_json(reference8)}};
    if (image_pixel) {
      out["image"] = {{"rgba8", array_json(*image_pixel)}};
      out["difference"] = {{"referenceToImage", max_level_difference(reference8, *image_pixel)},
                           {"explanation", Json::array({"nothing is hit at the pixel centre: the clear colour "
                                                        "(glClearColor), clamped to [0, 1]"})}};
    }
    return out;
  }
  const Object& object = scene.objects[static_cast<std::size_t>(s.object)];
  const LightingReport& r = s.report;
  out["object"] = s.object;
  out["shape"] = shape_name(object.shape.kind);
  out["face"] = s.back ? "back" : "front";
  out["material"] = s.back_material ? "backMaterial" : "material";
  out["shadeModel"] = name_of(e.shade_model);
  out["point"] = {{"eye", vec(s.position_eye)}, {"object", vec(s.position_object)}};
  out["normal"] = vec(r.normal);
  out["viewer"] = vec(r.view_dir);
  out["emission"] = term(r.emission, "GL_EMISSION");
  out["globalAmbient"] = term(r.global_ambient, "GL_LIGHT_MODEL_AMBIENT·GL_AMBIENT(material)");
  Json lights = Json::array();
  std::size_t reported = 0;
  for (std::size_t i = 0; i < scene.lights.size() && reported < r.lights.size(); ++i) {
    if (!scene.lights[i].enabled) continue;
    lights.push_back(light_json(scene, static_cast<int>(i), r.lights[reported++], scene.light_model.specular_term));
  }
  out["lights"] = lights;
  const bool separate = scene.light_model.color_control == ColorControl::separate_specular;
  out["sum"] = {{"primary", vec(r.primary)},
                {"secondary", vec(r.secondary)},
                {"primaryClamped", vec(glm::dvec3(s.lit.primary))},
                {"secondaryClamped", vec(s.lit.secondary)},
                {"color", vec(s.color)},
                {"rule", separate ? "clamp(clamp(c_pri) + clamp(c_sec)), alpha = GL_DIFFUSE(material).a"
                                  : "clamp(c_pri), alpha = GL_DIFFUSE(material).a"}};
  out["reference"] = {{"color", vec(s.color)}, {"rgba8", array_json(reference8)}};

  std::optional<std::array<int, 4>> predicted8;
  if (e.gl) {
    const ExplainedTriangle& t = *e.gl;
    Json vertices = Json::array();
    for (const ExplainedVertex& v : t.vertices)
      vertices.push_back({{"index", v.index},
                          {"eye", vec(v.position_eye)},
                          {"normal", vec(v.normal_eye)},
                          {"primary", vec(v.lit.primary)},
                          {"secondary", vec(v.lit.secondary)},
                          {"rgba8", levels(v.lit.sum())}});
    predicted8 = as_levels(t.predicted);
    out["gl"] = {{"triangle", t.triangle},
                 {"weights", Json::array({tidy(t.weights[0]), tidy(t.weights[1]), tidy(t.weights[2])})},
                 {"face", t.back ? "back" : "front"},
                 {"vertices", vertices},
                 {"provokingVertex", 2},
                 {"normal", vec(t.normal_eye)},
                 {"predicted", vec(t.predicted)},
                 {"predictedRgba8", array_json(*predicted8)}};
  } else {
    out["gl"] = nullptr;
  }
  if (!image_pixel) return out;
  out["image"] = {{"rgba8", array_json(*image_pixel)}, {"samples", scene.samples}};
  Json why = Json::array();
  const char* model = e.shade_model == ShadeModel::flat     ? "flat: the whole triangle takes its provoking (last) vertex's colour, lit with that vertex's normal"
                      : e.shade_model == ShadeModel::smooth ? "smooth (Gouraud): the three vertices are lit and their colours interpolated, so the equation is not evaluated at this point"
                                                            : "phong: the tessellated triangle's position and interpolated unit vertex normals are lit per fragment, not the exact surface";
  Json difference;
  difference["referenceToImage"] = max_level_difference(reference8, *image_pixel);
  if (predicted8) {
    difference["referenceToPredicted"] = max_level_difference(reference8, *predicted8);
    difference["predictedToImage"] = max_level_difference(*predicted8, *image_pixel);
    why.push_back(std::string("shade model ") + model + " (referenceToPredicted)");
    why.push_back("predictedToImage: GL computes in float32 and converts to 8 bits; a pixel on a triangle's edge may be drawn by its neighbour");
  } else {
    why.push_back("the pixel centre misses the object's tessellation (a silhouette: the polygon is inside the exact surface)");
  }
  if (scene.samples > 1) why.push_back("multisampling: the image averages " + std::to_string(scene.samples) + " samples of the pixel, the explanation is its centre");
  why.push_back("quantization: each 8-bit value is round(255·c), up to half a level from the exact colour");
  difference["explanation"] = why;
  out["difference"] = difference;
  return out;
}

namespace {

std::string fixed(double v, int digits = 4) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}
std::string numbers(const Json& a, int digits = 4) {
  if (a.is_null()) return "-";
  std::string out = "(";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i) out += ", ";
    out += a[i].is_number_integer() ? std::to_string(a[i].get<long long>()) : fixed(a[i].get<double>(), digits);
  }
  return out + ")";
}
std::string rgb(const Json& t) { return numbers(t.at("rgb")); }

}  // namespace

std::string explain_table(const Json& a) {
  std::ostringstream out;
  out << "pixel (" << a.at("x").get<int>() << ", " << a.at("y").get<int>() << ")";
  if (a.contains("terms")) out << "  terms " << a.at("terms").dump();
  out << "\n";
  if (!a.at("hit").get<bool>()) {
    out << "  nothing hit: background " << numbers(a.at("background")) << "\n";
    if (a.contains("image")) out << "  GL image rgba8 " << numbers(a.at("image").at("rgba8")) << "\n";
    return out.str();
  }
  out << "  object " << a.at("object").get<int>() << " (" << a.at("shape").get<std::string>() << "), "
      << a.at("face").get<std::string>() << " face, " << a.at("material").get<std::string>() << ", shadeModel "
      << a.at("shadeModel").get<std::string>() << "\n";
  out << "  point (eye)   " << numbers(a.at("point").at("eye")) << "\n";
  out << "  normal n      " << numbers(a.at("normal")) << "\n";
  out << "  viewer v      " << numbers(a.at("viewer")) << "\n\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %-22s %-30s %s\n", "term", "rgb", "GL");
  out << line;
  auto row = [&](const std::string& name, const Json& t) {
    std::snprintf(line, sizeof line, "  %-22s %-30s %s\n", name.c_str(), rgb(t).c_str(),
                  t.at("gl").get<std::string>().c_str());
    out << line;
  };
  row("emission", a.at("emission"));
  row("global ambient", a.at("globalAmbient"));
  for (const Json& l : a.at("lights")) {
    const std::string name = "light " + std::to_string(l.at("light").get<int>());
    out << "  " << name << " (" << l.at("type").get<std::string>() << "): L " << numbers(l.at("L"));
    if (!l.at("distance").is_null())
      out << ", d " << fixed(l.at("distance").get<double>()) << ", att " << fixed(l.at("attenuation").get<double>());
    if (!l.at("spot").is_null()) {
      const Json& spot = l.at("spot");
      out << ", spot angle " << fixed(spot.at("angleDeg").get<double>(), 3) << "° (cutoff "
          << fixed(spot.at("cutoffDeg").get<double>(), 3) << "°" << (spot.at("excluded").get<bool>() ? ", excluded" : "")
          << ") factor " << fixed(spot.at("factor").get<double>());
    }
    out << "\n      n·L " << fixed(l.at("nDotL").get<double>()) << ", gate " << (l.at("gate").get<bool>() ? "open" : "shut");
    if (l.contains("halfVector") && !l.at("halfVector").is_null())
      out << ", h " << numbers(l.at("halfVector")) << ", n·h " << fixed(l.at("nDotH").get<double>());
    if (l.contains("reflection") && !l.at("reflection").is_null())
      out << ", r " << numbers(l.at("reflection")) << ", r·v " << fixed(l.at("rDotV").get<double>());
    out << ", power " << fixed(l.at("specularPower").get<double>()) << "\n";
    row("  ambient", l.at("ambient"));
    row("  diffuse", l.at("diffuse"));
    row("  specular", l.at("specular"));
  }
  const Json& sum = a.at("sum");
  out << "\n  c_pri (before clamp)  " << numbers(sum.at("primary")) << "\n";
  out << "  c_sec (before clamp)  " << numbers(sum.at("secondary")) << "\n";
  out << "  colour (clamped)      " << numbers(sum.at("color")) << "   " << sum.at("rule").get<std::string>() << "\n";
  out << "  reference rgba8       " << numbers(a.at("reference").at("rgba8")) << "\n";
  if (!a.at("gl").is_null()) {
    const Json& gl = a.at("gl");
    out << "  GL triangle " << gl.at("triangle").get<long long>() << " (" << gl.at("face").get<std::string>()
        << "), weights " << numbers(gl.at("weights")) << "\n";
    int k = 0;
    for (const Json& v : gl.at("vertices"))
      out << "    vertex " << v.at("index").get<unsigned>() << (k++ == 2 ? " (provoking)" : "") << ": normal "
          << numbers(v.at("normal")) << ", rgba8 " << numbers(v.at("rgba8")) << "\n";
    out << "  predicted (" << a.at("shadeModel").get<std::string>() << ") rgba8 " << numbers(gl.at("predictedRgba8")) << "\n";
  }
  if (a.contains("image")) {
    out << "  GL image rgba8        " << numbers(a.at("image").at("rgba8")) << "\n";
    const Json& d = a.at("difference");
    out << "  difference: reference→image " << d.at("referenceToImage").get<int>() << " levels";
    if (d.contains("referenceToPredicted"))
      out << " (reference→predicted " << d.at("referenceToPredicted").get<int>() << ", predicted→image "
          << d.at("predictedToImage").get<int>() << ")";
    out << "\n";
    for (const Json& why : d.at("explanation")) out << "    - " << why.get<std::string>() << "\n";
  }
  return out.str();
}

}  // namespace glint
