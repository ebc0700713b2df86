// Comparing two decoded images in 8-bit units (1 = one level of 255), with
// OpenImageIO's ImageBufAlgo: the metrics of POST /v1/compare and the error
// heat map. Over all four channels, RGBA.
#pragma once

#include <array>
#include <optional>

#include "renderer/image_io.h"
#include "renderer/renderer.h"

namespace glint {

struct WorstPixel {
  int x = 0, y = 0;               // top row first
  std::array<double, 4> a{}, b{};  // RGBA in 8-bit units
};

struct ImageComparison {
  int width = 0, height = 0;
  double max_error = 0;   // largest |a - b| of any channel
  double mean_error = 0;  // mean |a - b| over every channel of every pixel
  double rmse = 0;        // root of the mean squared difference, same set
  std::optional<double> psnr;  // dB, 20 log10(255 / rmse); none when identical
  // Fractions of the pixels whose largest channel error exceeds 1, 2, 8 levels.
  double fraction_over_1 = 0, fraction_over_2 = 0, fraction_over_8 = 0;
  std::optional<WorstPixel> worst;  // the pixel holding max_error; none when identical
};

// Throws glint::Error when the sizes or channel counts differ.
ImageComparison compare_images(const DecodedImage& a, const DecodedImage& b);

// An 8-bit image's first `channels` channels (3: RGB, alpha left out) as a
// DecodedImage in [0,1], as decode_image() gives a PNG: for comparing images
// rendered in-process with compare_images(). The image must be 8-bit RGBA
// (asserted).
DecodedImage decoded_channels(const Image& image, int channels);

// The largest channel error of each pixel through OIIO's "inferno" colour
// map: 0 is black-purple, full_scale_levels and more the map's yellow,
// linear between. Opaque 8-bit RGBA. Throws glint::Error as compare_images.
Image error_heatmap(const DecodedImage& a, const DecodedImage& b, double full_scale_levels = 16);

}  // namespace glint
