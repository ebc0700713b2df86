// Internal to api/: reading the scene's "terms" (api/terms.h) for parse.cpp.
#pragma once

#include <string>
#include <vector>

#include "api/parse_internal.h"

namespace glint::parsing {

// The terms at pointer, checked (a known name, a light index below
// light_count, no name twice) and sorted in term_rank() order; empty when
// any is wrong (each problem reported).
template <class J>
std::vector<std::string> read_terms(Context& ctx, const std::string& pointer, const J& value,
                                    std::size_t light_count);

}  // namespace glint::parsing
