// The OpenAPI 3.1 document served at /openapi.json. Its scene schema is the
// validator's own (api/schema.h), so the two cannot drift.
#pragma once

#include <nlohmann/json.hpp>

#include "api/limits.h"

namespace glint {

nlohmann::ordered_json openapi_document(const Limits& limits, std::int64_t max_body);

}  // namespace glint
