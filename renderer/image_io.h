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

struct EncodeOptions {
  int png_compression = 6;  // zlib level 0..9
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
