// A PNG writer over libdeflate, for the hot path: 8- and 16-bit RGB (an
// opaque image: renderer/image_io.h stored_channels) or RGBA, one
// filter for every row, one IDAT chunk. OpenImageIO (renderer/image_io.h)
// stays for EXR, for decoding and for comparisons; docs/PERFORMANCE.md has
// the measurements behind the choice (OIIO's zlib writer at level 6 spent
// ~20 ms on a 512x512 image, this one ~3 ms at level 1).
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/renderer.h"

namespace glint {

enum class PngFilter : std::uint8_t { none = 0, sub = 1, up = 2, average = 3, paeth = 4 };

// level: libdeflate's 0 (stored) .. 12; glint exposes 0..9 like zlib.
std::vector<std::uint8_t> encode_png(const Image& image, int level, PngFilter filter = PngFilter::up);

}  // namespace glint
