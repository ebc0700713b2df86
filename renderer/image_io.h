// Encoding images in memory through OpenImageIO: PNG 8-bit, PNG 16-bit, EXR
// float. Deterministic: the same pixels give the same bytes (the EXR writer's
// DateTime stamp is pinned).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/renderer.h"

namespace glint {

enum class PngEncoder { libdeflate, oiio };

struct EncodeOptions {
  // zlib-like level 0 (stored) .. 9. The default is chosen by measurement
  // (docs/PERFORMANCE.md): level 1 with the Up filter costs a fraction of
  // OIIO's level 6 for a modestly larger file.
  int png_compression = kDefaultPngCompression;
  PngEncoder png_encoder = PngEncoder::libdeflate;  // oiio: for comparison and benchmarks
  static constexpr int kDefaultPngCompression = 1;
};

std::vector<std::uint8_t> encode_image(const Image& image, const EncodeOptions& options = {});

// MIME type of the encoding: "image/png" or "image/x-exr".
std::string_view mime_type(ImageFormat format);

// Decodes a PNG or EXR held in memory into float RGBA (for tests and compare).
struct DecodedImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // width*height*channels, top row first, [0,1] for PNG
};
DecodedImage decode_image(const std::vector<std::uint8_t>& bytes);

}  // namespace glint
