// Encoding images in memory: PNG 8-bit and 16-bit (renderer/png_encoder.h,
// or OpenImageIO), EXR float (OpenImageIO); RGB when opaque. Deterministic: the same pixels give the same bytes (the EXR writer's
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

// Encodes only the channels the image holds: RGB when every pixel is opaque
// (stored_channels), else RGBA. The same pixels give the same bytes.
std::vector<std::uint8_t> encode_image(const Image& image, const EncodeOptions& options = {});

// 3 when every pixel's alpha is its format's largest value (255, 65535,
// 1.0f: an opaque image, whose alpha says nothing), else 4.
int stored_channels(const Image& image);

// MIME type of the encoding: "image/png" or "image/x-exr".
std::string_view mime_type(ImageFormat format);

// Decodes a PNG or EXR held in memory into float RGBA (for tests and compare).
struct DecodedImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // width*height*channels, top row first, [0,1] for PNG
};
DecodedImage decode_image(const std::vector<std::uint8_t>& bytes);

}  // namespace glint
