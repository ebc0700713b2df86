#include "renderer/compare.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cassert>
#include <cmath>
#include <string>

#include "renderer/error.h"

namespace glint {
namespace {

constexpr double kLevels = 255;  // one 8-bit level is 1/255

// A level count as a threshold in OIIO's float units. "Exceeds N levels"
// means more than N by a thousandth of a level, so that an 8-bit difference
// of exactly N (N/255 after float rounding) never counts.
float threshold(double levels) { return static_cast<float>((levels + 1e-3) / kLevels); }

void check_same_shape(const DecodedImage& a, const DecodedImage& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    throw Error("compare: images differ in shape: " + std::to_string(a.width) + "x" + std::to_string(a.height) + "x" +
                std::to_string(a.channels) + " and " + std::to_string(b.width) + "x" + std::to_string(b.height) + "x" +
                std::to_string(b.channels));
  if (a.width <= 0 || a.height <= 0 || a.channels <= 0) throw Error("compare: empty image");
}

OIIO::ImageBuf to_buffer(const DecodedImage& image) {
  OIIO::ImageBuf buffer(OIIO::ImageSpec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT));
  if (!buffer.set_pixels(buffer.roi(), OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw Error("compare: " + buffer.geterror());
  return buffer;
}

OIIO::ImageBufAlgo::CompareResults compare(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, double fail_levels,
                                           double warn_levels) {
  OIIO::ImageBufAlgo::CompareResults result =
      OIIO::ImageBufAlgo::compare(a, b, threshold(fail_levels), threshold(warn_levels));
  // OIIO 2.4 also sets result.error when pixels exceed the failure
  // threshold, which is data here, not a fault: only a buffer error throws.
  if (a.has_error() || b.has_error()) throw Error("compare: " + a.geterror() + b.geterror());
  return result;
}

// A float in [0,1] as 8-bit levels, rounded to 1e-4 of a level: float
// images carry ~6e-8 relative error (51/255 reads back as 51.000005), and
// 8-bit inputs must give integers.
double rounded_levels(double value) { return std::round(value * kLevels * 1e4) / 1e4; }

std::array<double, 4> pixel_levels(const OIIO::ImageBuf& buffer, int x, int y) {
  float values[4] = {0, 0, 0, 0};
  buffer.getpixel(x, y, 0, values, std::min(4, buffer.nchannels()));
  std::array<double, 4> levels{};
  for (int c = 0; c < 4; ++c) levels[c] = rounded_levels(values[c]);
  return levels;
}

}  // namespace

ImageComparison compare_images(const DecodedImage& a, const DecodedImage& b) {
  check_same_shape(a, b);
  OIIO::ImageBuf buffer_a = to_buffer(a), buffer_b = to_buffer(b);
  // nfail and nwarn count pixels with any channel over the threshold.
  OIIO::ImageBufAlgo::CompareResults over_1_2 = compare(buffer_a, buffer_b, 1, 2);
  OIIO::ImageBufAlgo::CompareResults over_8 = compare(buffer_a, buffer_b, 8, 8);
  const double pixels = static_cast<double>(a.width) * a.height;

  ImageComparison result;
  result.width = a.width;
  result.height = a.height;
  result.max_error = rounded_levels(over_1_2.maxerror);
  result.mean_error = over_1_2.meanerror * kLevels;
  result.rmse = over_1_2.rms_error * kLevels;
  result.fraction_over_1 = static_cast<double>(over_1_2.nfail) / pixels;
  result.fraction_over_2 = static_cast<double>(over_1_2.nwarn) / pixels;
  result.fraction_over_8 = static_cast<double>(over_8.nfail) / pixels;
  if (over_1_2.maxerror > 0) {
    result.psnr = 20 * std::log10(kLevels / result.rmse);
    WorstPixel worst;
    worst.x = over_1_2.maxx;
    worst.y = over_1_2.maxy;
    worst.a = pixel_levels(buffer_a, worst.x, worst.y);
    worst.b = pixel_levels(buffer_b, worst.x, worst.y);
    result.worst = worst;
  }
  return result;
}

DecodedImage decoded_channels(const Image& image, int channels) {
  assert(channels >= 1 && channels <= 4 && "decoded_channels(): channels must be 1 to 4");
  assert(image.rgba8.size() == static_cast<std::size_t>(image.width) * image.height * 4 &&
         "decoded_channels(): not an 8-bit RGBA image");
  DecodedImage out{image.width, image.height, channels, {}};
  out.pixels.reserve(image.rgba8.size() / 4 * channels);
  for (std::size_t p = 0; p < image.rgba8.size(); p += 4)
    for (int c = 0; c < channels; ++c) out.pixels.push_back(static_cast<float>(image.rgba8[p + c] / kLevels));
  return out;
}

Image error_heatmap(const DecodedImage& a, const DecodedImage& b, double full_scale_levels) {
  check_same_shape(a, b);
  namespace Algo = OIIO::ImageBufAlgo;
  OIIO::ImageBuf difference = Algo::absdiff(to_buffer(a), to_buffer(b));
  OIIO::ImageBuf largest = Algo::maxchan(difference);
  OIIO::ImageBuf scaled = Algo::clamp(Algo::mul(largest, static_cast<float>(kLevels / full_scale_levels)), 0.0f, 1.0f);
  OIIO::ImageBuf colours = Algo::color_map(scaled, 0, "inferno");
  if (colours.has_error() || colours.nchannels() != 3)
    throw Error("compare: heat map: " + colours.geterror());

  Image heatmap;
  heatmap.width = a.width;
  heatmap.height = a.height;
  heatmap.format = ImageFormat::png;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(a.width) * a.height * 3);
  if (!colours.get_pixels(colours.roi(), OIIO::TypeDesc::UINT8, rgb.data()))
    throw Error("compare: heat map: " + colours.geterror());
  heatmap.rgba8.resize(static_cast<std::size_t>(a.width) * a.height * 4);
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
    heatmap.rgba8[4 * i] = rgb[3 * i];
    heatmap.rgba8[4 * i + 1] = rgb[3 * i + 1];
    heatmap.rgba8[4 * i + 2] = rgb[3 * i + 2];
    heatmap.rgba8[4 * i + 3] = 255;
  }
  return heatmap;
}

}  // namespace glint
