// The compare metrics (renderer/compare.h) on images small enough to work out
// by hand: every number of POST /v1/compare, over R, G and B only, the same
// from 8-bit images, decoded floats and encoded PNG or EXR read strip by
// strip, and the heat map.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/compare.h"
#include "renderer/error.h"
#include "renderer/image_io.h"

namespace glint {
namespace {

// Four pixels of 100: the first the same in both, then R off by 1, G by 3,
// B by 10 with alpha by 50.
std::pair<Image, Image> four_pixels() {
  Image a;
  a.width = 4;
  a.height = 1;
  a.rgba8.assign(16, 100);
  Image b = a;
  b.rgba8[4] += 1;
  b.rgba8[9] += 3;
  b.rgba8[14] += 10;
  b.rgba8[15] += 50;
  return {a, b};
}

TEST(Compare, MetricsOverRgbAreTheHandWorkedOnes) {
  const auto [a, b] = four_pixels();
  const ImageComparison c = compare_images(decoded_channels(a, 3), decoded_channels(b, 3));
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.height, 1);
  EXPECT_DOUBLE_EQ(c.max_error, 10);
  EXPECT_NEAR(c.mean_error, 14.0 / 12, 1e-5);  // 1 + 3 + 10 over 12 channels
  EXPECT_NEAR(c.rmse, std::sqrt(110.0 / 12), 1e-5);
  ASSERT_TRUE(c.psnr);
  EXPECT_NEAR(*c.psnr, 20 * std::log10(255 / std::sqrt(110.0 / 12)), 1e-4);
  EXPECT_DOUBLE_EQ(c.fraction_over_1, 0.5);  // an error of exactly 1 is not over 1
  EXPECT_DOUBLE_EQ(c.fraction_over_2, 0.5);
  EXPECT_DOUBLE_EQ(c.fraction_over_8, 0.25);
  ASSERT_TRUE(c.worst);
  EXPECT_EQ(c.worst->x, 3);
  EXPECT_EQ(c.worst->y, 0);
  EXPECT_DOUBLE_EQ(c.worst->a[2], 100);
  EXPECT_DOUBLE_EQ(c.worst->b[2], 110);
}

TEST(Compare, AlphaNeverCounts) {
  const auto [a, b] = four_pixels();
  const ImageComparison c = compare_images(decoded_channels(a, 4), decoded_channels(b, 4));
  EXPECT_DOUBLE_EQ(c.max_error, 10);           // not alpha's 50
  EXPECT_NEAR(c.mean_error, 14.0 / 12, 1e-5);  // over R, G, B: as with 3 channels
  EXPECT_NEAR(c.rmse, std::sqrt(110.0 / 12), 1e-5);
  EXPECT_DOUBLE_EQ(c.fraction_over_8, 0.25);
  ASSERT_TRUE(c.worst);
  EXPECT_DOUBLE_EQ(c.worst->b[3], 150);  // alpha shown, not compared
  // Only alpha differs: identical.
  Image alpha_only = a;
  alpha_only.rgba8[3] = 0;
  EXPECT_EQ(compare_images(a, alpha_only).max_error, 0);
}

void expect_same_metrics(const ImageComparison& x, const ImageComparison& y) {
  EXPECT_EQ(x.width, y.width);
  EXPECT_EQ(x.height, y.height);
  EXPECT_DOUBLE_EQ(x.max_error, y.max_error);
  EXPECT_NEAR(x.mean_error, y.mean_error, 1e-5);
  EXPECT_NEAR(x.rmse, y.rmse, 1e-5);
  EXPECT_EQ(x.fraction_over_1, y.fraction_over_1);
  EXPECT_EQ(x.fraction_over_2, y.fraction_over_2);
  EXPECT_EQ(x.fraction_over_8, y.fraction_over_8);
  ASSERT_EQ(x.worst.has_value(), y.worst.has_value());
  if (!x.worst) return;
  EXPECT_EQ(x.worst->x, y.worst->x);
  EXPECT_EQ(x.worst->y, y.worst->y);
  EXPECT_EQ(x.worst->a, y.worst->a);
  EXPECT_EQ(x.worst->b, y.worst->b);
}

TEST(Compare, EightBitImagesGiveTheDecodedImagesMetrics) {
  const auto [a, b] = four_pixels();
  expect_same_metrics(compare_images(a, b), compare_images(decoded_channels(a, 4), decoded_channels(b, 4)));
}

// 50 x 70 (three strips of decoding): a ramp, and b off by 5 in G at one
// pixel of the last strip and by 2 in R over its row 40.
std::pair<Image, Image> ramp_pair() {
  Image a;
  a.width = 50;
  a.height = 70;
  a.rgba8.resize(50 * 70 * 4);
  for (std::size_t i = 0; i < a.rgba8.size(); ++i) a.rgba8[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 255 : i % 200);
  Image b = a;
  b.rgba8[4 * (66 * 50 + 7) + 1] += 5;
  for (int x = 0; x < 50; ++x) b.rgba8[4 * (40 * 50 + x)] += 2;
  return {a, b};
}

TEST(Compare, EncodedPngsAreComparedStripByStripWithTheSameMetrics) {
  const auto [a, b] = ramp_pair();
  const EncodedComparison encoded = compare_encoded(encode_image(a), encode_image(b), false);
  const ImageComparison in_memory = compare_images(a, b);
  expect_same_metrics(encoded.metrics, in_memory);
  EXPECT_EQ(encoded.metrics.worst->x, 7);
  EXPECT_EQ(encoded.metrics.worst->y, 66);
  EXPECT_DOUBLE_EQ(encoded.metrics.max_error, 5);
  EXPECT_NEAR(encoded.metrics.mean_error, (5.0 + 2 * 50) / (50 * 70 * 3), 1e-9);
  EXPECT_DOUBLE_EQ(encoded.metrics.fraction_over_1, 51.0 / (50 * 70));
  EXPECT_DOUBLE_EQ(encoded.metrics.fraction_over_2, 1.0 / (50 * 70));  // 2 is not over 2
  EXPECT_TRUE(encoded.heatmap_png.empty());
}

TEST(Compare, EncodedExrsAreComparedAsFloats) {
  auto [a, b] = ramp_pair();
  const ImageComparison png = compare_images(a, b);
  for (Image* image : {&a, &b}) {
    image->format = ImageFormat::exr;
    for (std::uint8_t level : image->rgba8) image->rgba32f.push_back(static_cast<float>(level / 255.0));
  }
  expect_same_metrics(compare_encoded(encode_image(a), encode_image(b), false).metrics, png);
}

TEST(Compare, HeatmapIsAnRgbPngOfTheLargestError) {
  const auto [a, b] = ramp_pair();
  const EncodedComparison encoded = compare_encoded(encode_image(a), encode_image(b), true);
  const DecodedImage heatmap = decode_image(encoded.heatmap_png);
  EXPECT_EQ(heatmap.width, 50);
  EXPECT_EQ(heatmap.height, 70);
  ASSERT_EQ(heatmap.channels, 3);
  const auto pixel = [&](int x, int y) { return &heatmap.pixels[3 * (static_cast<std::size_t>(y) * 50 + x)]; };
  const float *none = pixel(0, 0), *two = pixel(3, 40), *five = pixel(7, 66);
  EXPECT_LT(none[0] + none[1] + none[2], 0.1f);  // inferno's black
  EXPECT_GT(two[0], none[0]);                     // brighter with the error
  EXPECT_GT(five[0], two[0]);
  EXPECT_EQ(pixel(9, 9)[0], none[0]);  // every error-free pixel alike
}

TEST(Compare, EncodedShapesMustAgree) {
  const auto [a, b] = ramp_pair();
  EXPECT_THROW(compare_encoded(encode_image(a), encode_image(four_pixels().first), false), Error);
  const ImageShape shape = encoded_shape(encode_image(a));
  EXPECT_EQ(shape.width, 50);
  EXPECT_EQ(shape.height, 70);
  EXPECT_EQ(shape.channels, stored_channels(a));
}

TEST(Compare, IdenticalImagesHaveNoWorstPixelAndNoPsnr) {
  const auto [a, b] = four_pixels();
  const ImageComparison c = compare_images(decoded_channels(a, 3), decoded_channels(a, 3));
  EXPECT_EQ(c.max_error, 0);
  EXPECT_EQ(c.mean_error, 0);
  EXPECT_FALSE(c.psnr);
  EXPECT_FALSE(c.worst);
}

TEST(Compare, ShapesMustAgree) {
  const auto [a, b] = four_pixels();
  EXPECT_THROW(compare_images(decoded_channels(a, 1), decoded_channels(a, 3)), Error);
  Image tall = a;
  tall.width = 2;
  tall.height = 2;
  EXPECT_THROW(compare_images(decoded_channels(a, 3), decoded_channels(tall, 3)), Error);
}

TEST(Compare, AnOpaqueRgbImageComparesWithAnRgbaOne) {
  // An opaque image is encoded without alpha: RGB against RGBA compares
  // R, G and B, and the RGB side's worst pixel shows alpha 255.
  auto [a, b] = ramp_pair();
  b.rgba8[3] = 254;  // b is no longer opaque: RGBA
  ASSERT_EQ(stored_channels(a), 3);
  ASSERT_EQ(stored_channels(b), 4);
  const ImageComparison in_memory = compare_images(a, b);
  const EncodedComparison encoded = compare_encoded(encode_image(a), encode_image(b), false);
  expect_same_metrics(encoded.metrics, in_memory);
  expect_same_metrics(compare_images(decoded_channels(a, 3), decoded_channels(b, 4)), in_memory);
  ASSERT_TRUE(encoded.metrics.worst);
  EXPECT_EQ(encoded.metrics.worst->a[3], 255);
  EXPECT_EQ(encoded.metrics.worst->b[3], b.rgba8[4 * (66 * 50 + 7) + 3]);
}

}  // namespace
}  // namespace glint
