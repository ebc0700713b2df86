// Strong entity tags for rendered images: the same canonical scene gives the
// same tag, and so the same cache entry. The canonical text carries every
// setting of the output (format, pngCompression resolved, renderer).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace glint {

// SHA-256 (FIPS 180-4) of the bytes.
std::array<std::uint8_t, 32> sha256(std::string_view bytes);
std::string to_hex(const std::uint8_t* bytes, std::size_t count);

// "\"<32 hex digits>\"": the first 128 bits of SHA-256 over the canonical
// scene text and the glint version.
std::string image_etag(std::string_view canonical_scene);

// RFC 9110 §13.1.2: does an If-None-Match value ("*", or a list of tags,
// weak or strong) match this tag? Weak comparison, as the RFC asks.
bool if_none_match_matches(std::string_view header, std::string_view etag);

}  // namespace glint
