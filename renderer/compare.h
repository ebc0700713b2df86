// Comparing two images in 8-bit units (1 = one level of 255): the metrics of
// POST /v1/compare, of the sweep and of the tests, and the error heat map.
//
// Image error has one definition, here: over the R, G and B channels, as
// OpenImageIO's idiff and the web page report it. Alpha never counts (a
// renderer's coverage differences show in the colour channels already).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/image_io.h"
#include "renderer/renderer.h"

namespace glint {

struct WorstPixel {
  int x = 0, y = 0;                // top row first
  std::array<double, 4> a{}, b{};  // RGBA in 8-bit units (alpha shown, not compared; 255 where an image has none)
};

struct ImageComparison {
  int width = 0, height = 0;
  double max_error = 0;   // largest |a - b| of R, G or B of any pixel
  double mean_error = 0;  // mean |a - b| over R, G and B of every pixel
  double rmse = 0;        // root of the mean squared difference, same set
  std::optional<double> psnr;  // dB, 20 log10(255 / rmse); none when identical
  // Fractions of the pixels whose largest R, G or B error exceeds 1, 2, 8 levels.
  double fraction_over_1 = 0, fraction_over_2 = 0, fraction_over_8 = 0;
  std::optional<WorstPixel> worst;  // the first pixel (row by row) holding max_error; none when identical
};

// Decoded images (at least 3 channels compared, fewer if the images have
// fewer; an RGB image and an RGBA one compare, as an opaque image is encoded
// without alpha). Throws glint::Error when the sizes differ, or the channel
// counts differ and one has fewer than three.
ImageComparison compare_images(const DecodedImage& a, const DecodedImage& b);

// Two 8-bit RGBA images as rendered in-process, without copying them.
// Throws glint::Error when the sizes differ or either is not 8-bit RGBA.
ImageComparison compare_images(const Image& a, const Image& b);

// An 8-bit image's first `channels` channels as a DecodedImage in [0,1], as
// decode_image() gives a PNG. The image must be 8-bit RGBA (asserted).
DecodedImage decoded_channels(const Image& image, int channels);

// Width, height and channel count of an encoded PNG or EXR, from its header.
struct ImageShape {
  int width = 0, height = 0, channels = 0;
};
ImageShape encoded_shape(const std::vector<std::uint8_t>& bytes);

// Two encoded images (PNG or EXR, as /v1/render answers) compared strip by
// strip as they are decoded: neither is ever held decoded, and two 8-bit
// PNGs are read as 8-bit. With heatmap, also the heat map as an 8-bit RGB
// PNG, written as its rows are computed: each pixel's largest R, G or B
// error through OIIO's "inferno" colour map, 0 black-purple, 16 levels and
// more yellow, linear between. Throws glint::Error when the shapes differ
// (as for decoded images).
struct EncodedComparison {
  ImageComparison metrics;
  std::vector<std::uint8_t> heatmap_png;  // empty unless asked for
};
EncodedComparison compare_encoded(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                                  bool heatmap);

}  // namespace glint
