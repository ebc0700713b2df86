#include "api/model_catalog.h"

#include <cmath>

#include "api/scene.h"

namespace glint {

glm::dmat4 fit_matrix(const glm::dvec3& bounds_min, const glm::dvec3& bounds_max) {
  const glm::dvec3 centre = 0.5 * (bounds_min + bounds_max);
  const double half_diagonal = 0.5 * length_of(bounds_max - bounds_min);
  // A single point (or an empty model) has no extent to scale: only centred.
  const double scale = half_diagonal > 0 && std::isfinite(half_diagonal) ? 1 / half_diagonal : 1;
  glm::dmat4 m(scale);
  m[3] = glm::dvec4(-centre * scale, 1);
  return m;
}

std::optional<ModelInfo> info_from_json(const nlohmann::json& json) {
  try {
    ModelInfo info;
    info.id = json.at("id").get<std::string>();
    info.format = json.at("format").get<std::string>();
    info.vertices = json.at("vertices").get<std::int64_t>();
    info.triangles = json.at("triangles").get<std::int64_t>();
    const auto& bounds = json.at("bounds");
    for (int k = 0; k < 3; ++k) {
      info.bounds_min[k] = bounds.at("min").at(k).get<double>();
      info.bounds_max[k] = bounds.at("max").at(k).get<double>();
    }
    info.file_bytes = json.at("fileBytes").get<std::int64_t>();
    return info;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace glint
