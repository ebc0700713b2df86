// Strong entity tags for rendered images: the same canonical scene gives the
// same tag, and so the same cache entry. The canonical text carries every
// setting of the output (format, pngCompression resolved, renderer).
#pragma once

#include <string>
#include <string_view>

#include "renderer/renderer.h"
#include "renderer/sha256.h"

namespace glint {

// What makes a worker's bytes its own beyond the scene: GL_RENDERER and
// GL_VERSION from its hello. Replicas on different drivers (llvmpipe here,
// a GPU's driver there) may rasterize the same scene differently, so they
// must never share a strong tag.
std::string renderer_identity(const GlInfo& gl);

// "\"<32 hex digits>\"": the first 128 bits of SHA-256 over the canonical
// scene text, the glint version and the renderer's identity.
std::string image_etag(std::string_view canonical_scene, std::string_view identity);

// RFC 9110 §13.1.2: does an If-None-Match value ("*", or a list of tags,
// weak or strong) match this tag? Weak comparison, as the RFC asks.
bool if_none_match_matches(std::string_view header, std::string_view etag);

}  // namespace glint
