#include "renderer/compare.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>

#include "renderer/encoded_input.h"
#include "renderer/error.h"

namespace glint {
namespace {

constexpr double kLevels = 255;  // one 8-bit level is 1/255
constexpr int kCompared = 3;     // R, G, B
constexpr double kThresholds[] = {1, 2, 8};
// "Exceeds N levels" means more than N by a thousandth of a level, so that an
// 8-bit difference of exactly N decoded as floats (N/255 after rounding)
// never counts.
constexpr double kThresholdMargin = 1e-3;
// The heat map's full scale, and its colour table's steps: 1/255 of a level,
// so that every 8-bit error (a whole number of levels) is a step exactly.
constexpr double kHeatFullScale = 16;
constexpr int kHeatSteps = static_cast<int>(kHeatFullScale * kLevels);
// Rows decoded at a time: a strip of a 4096-wide float RGBA image is 2 MiB.
constexpr int kStripRows = 32;

// Levels rounded to 1e-4 of a level: float images carry ~6e-8 relative error
// (51/255 reads back as 51.000005), and 8-bit inputs must give integers.
double rounded(double levels) { return std::round(levels * 1e4) / 1e4; }

// OIIO's "inferno" map sampled at every step, as 8-bit RGB.
const std::vector<std::uint8_t>& inferno_table() {
  static const std::vector<std::uint8_t> table = [] {
    OIIO::ImageBuf ramp(OIIO::ImageSpec(kHeatSteps + 1, 1, 1, OIIO::TypeDesc::FLOAT));
    for (int i = 0; i <= kHeatSteps; ++i) {
      const float value = static_cast<float>(i) / kHeatSteps;
      ramp.setpixel(i, 0, &value, 1);
    }
    const OIIO::ImageBuf colours = OIIO::ImageBufAlgo::color_map(ramp, 0, "inferno");
    std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(kHeatSteps + 1));
    if (colours.has_error() || colours.nchannels() != 3 ||
        !colours.get_pixels(colours.roi(), OIIO::TypeDesc::UINT8, rgb.data()))
      throw Error("compare: heat map colours: " + colours.geterror());
    return rgb;
  }();
  return table;
}

// The one definition of image error, accumulated a row at a time.
class ErrorSum {
 public:
  // a and b sample a pixel in channels_a and channels_b samples (an opaque
  // image may have no alpha): the first three count.
  ErrorSum(int width, int height, int channels_a, int channels_b)
      : width_(width), height_(height), channels_a_(channels_a), channels_b_(channels_b),
        compared_(std::min({channels_a, channels_b, kCompared})) {}

  // Row y of both images, samples times to_levels in 8-bit levels (full_scale
  // a sample's largest value: the alpha of an image without one). heat_rgb,
  // when given, receives the row of the heat map.
  template <class T>
  void add_row(int y, const T* a, const T* b, double to_levels, double full_scale, std::uint8_t* heat_rgb) {
    for (int x = 0; x < width_; ++x, a += channels_a_, b += channels_b_) {
      double largest = 0;
      for (int c = 0; c < compared_; ++c) {
        const double error = std::abs(static_cast<double>(a[c]) - static_cast<double>(b[c])) * to_levels;
        sum_ += error;
        sum_squares_ += error * error;
        largest = std::max(largest, error);
      }
      for (int t = 0; t < 3; ++t) over_[t] += largest > kThresholds[t] + kThresholdMargin;
      if (largest > max_) {
        max_ = largest;
        worst_ = WorstPixel{x, y, levels(a, channels_a_, to_levels, full_scale),
                            levels(b, channels_b_, to_levels, full_scale)};
      }
      if (heat_rgb != nullptr) {
        const double step = std::min(std::round(largest * kHeatSteps / kHeatFullScale), double{kHeatSteps});
        std::memcpy(heat_rgb + 3 * x, &inferno_table()[3 * static_cast<std::size_t>(step)], 3);
      }
    }
  }

  ImageComparison result() const {
    const double pixels = static_cast<double>(width_) * height_;
    ImageComparison out;
    out.width = width_;
    out.height = height_;
    out.max_error = rounded(max_);
    out.mean_error = sum_ / (pixels * compared_);
    out.rmse = std::sqrt(sum_squares_ / (pixels * compared_));
    out.fraction_over_1 = static_cast<double>(over_[0]) / pixels;
    out.fraction_over_2 = static_cast<double>(over_[1]) / pixels;
    out.fraction_over_8 = static_cast<double>(over_[2]) / pixels;
    if (max_ > 0) out.psnr = 20 * std::log10(kLevels / out.rmse);
    out.worst = worst_;
    return out;
  }


 private:
  // RGBA; an RGB pixel is opaque.
  template <class T>
  static std::array<double, 4> levels(const T* pixel, int channels, double to_levels, double full_scale) {
    std::array<double, 4> out{};
    for (int c = 0; c < std::min(channels, 4); ++c) out[c] = rounded(static_cast<double>(pixel[c]) * to_levels);
    if (channels == 3) out[3] = rounded(full_scale * to_levels);
    return out;
  }

  int width_, height_, channels_a_, channels_b_, compared_;
  double sum_ = 0, sum_squares_ = 0, max_ = 0;
  std::int64_t over_[3] = {0, 0, 0};
  std::optional<WorstPixel> worst_;
};

// Same size, and channels that compare: the same count, or both at least RGB
// (an opaque image is encoded without alpha).
void check_same_shape(int aw, int ah, int ac, int bw, int bh, int bc) {
  if (aw != bw || ah != bh || (ac != bc && std::min(ac, bc) < kCompared))
    throw Error("compare: images differ in shape: " + std::to_string(aw) + "x" + std::to_string(ah) + "x" +
                std::to_string(ac) + " and " + std::to_string(bw) + "x" + std::to_string(bh) + "x" +
                std::to_string(bc));
  if (aw <= 0 || ah <= 0 || ac <= 0) throw Error("compare: empty image");
}

// An encoded image opened for reading a few rows at a time.
class Decoder {
 public:
  explicit Decoder(const std::vector<std::uint8_t>& bytes)
      : source_(bytes.data(), bytes.size()), input_(open_encoded(bytes, source_)) {}
  const OIIO::ImageSpec& spec() const { return input_->spec(); }
  int channels() const { return spec().nchannels; }
  void read(int y_begin, int y_end, OIIO::TypeDesc type, void* out) {
    if (!input_->read_scanlines(0, 0, y_begin, y_end, 0, 0, spec().nchannels, type, out))
      throw Error("OpenImageIO: reading rows " + std::to_string(y_begin) + ".." + std::to_string(y_end) +
                  " failed: " + input_->geterror());
  }

 private:
  OIIO::Filesystem::IOMemReader source_;
  std::unique_ptr<OIIO::ImageInput> input_;
};

// The heat map as an 8-bit RGB PNG, written through OIIO a strip at a time.
class HeatmapWriter {
 public:
  HeatmapWriter(int width, int height, std::vector<std::uint8_t>& png) : sink_(png) {
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", EncodeOptions::kDefaultPngCompression);
    output_ = OIIO::ImageOutput::create("heatmap.png");
    if (!output_ || !output_->set_ioproxy(&sink_) || !output_->open("heatmap.png", spec))
      throw Error("OpenImageIO: heat map PNG: " + (output_ ? output_->geterror() : OIIO::geterror()));
  }
  void write(int y_begin, int y_end, const std::uint8_t* rows) {
    if (!output_->write_scanlines(y_begin, y_end, 0, OIIO::TypeDesc::UINT8, rows))
      throw Error("OpenImageIO: heat map PNG: " + output_->geterror());
  }
  void close() {
    if (!output_->close()) throw Error("OpenImageIO: heat map PNG: " + output_->geterror());
  }

 private:
  OIIO::Filesystem::IOVecOutput sink_;
  std::unique_ptr<OIIO::ImageOutput> output_;
};

template <class T>
void compare_strips(Decoder& a, Decoder& b, ErrorSum& sum, HeatmapWriter* heat) {
  const int width = a.spec().width, height = a.spec().height;
  const OIIO::TypeDesc type = std::is_same_v<T, float> ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  const double to_levels = std::is_same_v<T, float> ? kLevels : 1, full_scale = std::is_same_v<T, float> ? 1 : 255;
  const std::size_t row_a = static_cast<std::size_t>(width) * a.channels();
  const std::size_t row_b = static_cast<std::size_t>(width) * b.channels();
  std::vector<T> strip_a(row_a * kStripRows), strip_b(row_b * kStripRows);
  std::vector<std::uint8_t> heat_rows(heat ? static_cast<std::size_t>(width) * 3 * kStripRows : 0);
  for (int y_begin = 0; y_begin < height; y_begin += kStripRows) {
    const int y_end = std::min(height, y_begin + kStripRows);
    a.read(y_begin, y_end, type, strip_a.data());
    b.read(y_begin, y_end, type, strip_b.data());
    for (int y = y_begin; y < y_end; ++y) {
      const std::size_t row = static_cast<std::size_t>(y - y_begin);
      sum.add_row(y, &strip_a[row * row_a], &strip_b[row * row_b], to_levels, full_scale,
                  heat ? &heat_rows[row * width * 3] : nullptr);
    }
    if (heat) heat->write(y_begin, y_end, heat_rows.data());
  }
}

}  // namespace

ImageComparison compare_images(const DecodedImage& a, const DecodedImage& b) {
  check_same_shape(a.width, a.height, a.channels, b.width, b.height, b.channels);
  ErrorSum sum(a.width, a.height, a.channels, b.channels);
  const std::size_t row_a = static_cast<std::size_t>(a.width) * a.channels;
  const std::size_t row_b = static_cast<std::size_t>(b.width) * b.channels;
  for (int y = 0; y < a.height; ++y) sum.add_row(y, &a.pixels[y * row_a], &b.pixels[y * row_b], kLevels, 1, nullptr);
  return sum.result();
}

ImageComparison compare_images(const Image& a, const Image& b) {
  for (const Image* image : {&a, &b})
    if (image->rgba8.size() != static_cast<std::size_t>(image->width) * image->height * 4)
      throw Error("compare: not an 8-bit RGBA image");
  check_same_shape(a.width, a.height, 4, b.width, b.height, 4);
  ErrorSum sum(a.width, a.height, 4, 4);
  const std::size_t row_bytes = static_cast<std::size_t>(a.width) * 4;
  for (int y = 0; y < a.height; ++y)
    sum.add_row(y, &a.rgba8[y * row_bytes], &b.rgba8[y * row_bytes], 1, 255, nullptr);
  return sum.result();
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

ImageShape encoded_shape(const std::vector<std::uint8_t>& bytes) {
  const Decoder decoder(bytes);
  return {decoder.spec().width, decoder.spec().height, decoder.spec().nchannels};
}

EncodedComparison compare_encoded(const std::vector<std::uint8_t>& a_bytes, const std::vector<std::uint8_t>& b_bytes,
                                  bool heatmap) {
  Decoder a(a_bytes), b(b_bytes);
  const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
  check_same_shape(sa.width, sa.height, sa.nchannels, sb.width, sb.height, sb.nchannels);
  EncodedComparison out;
  std::optional<HeatmapWriter> heat;
  if (heatmap) heat.emplace(sa.width, sa.height, out.heatmap_png);
  ErrorSum sum(sa.width, sa.height, sa.nchannels, sb.nchannels);
  if (sa.format == OIIO::TypeDesc::UINT8 && sb.format == OIIO::TypeDesc::UINT8)
    compare_strips<std::uint8_t>(a, b, sum, heat ? &*heat : nullptr);
  else
    compare_strips<float>(a, b, sum, heat ? &*heat : nullptr);
  if (heat) heat->close();
  out.metrics = sum.result();
  return out;
}

}  // namespace glint
