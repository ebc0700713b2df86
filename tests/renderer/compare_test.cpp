// The compare metrics (renderer/compare.h) on images small enough to work out
// by hand: every number of POST /v1/compare, and decoded_channels() leaving
// alpha out when asked.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/compare.h"
#include "renderer/error.h"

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

TEST(Compare, AlphaCountsOnlyWhenItsChannelIsKept) {
  const auto [a, b] = four_pixels();
  const ImageComparison c = compare_images(decoded_channels(a, 4), decoded_channels(b, 4));
  EXPECT_DOUBLE_EQ(c.max_error, 50);
  EXPECT_NEAR(c.mean_error, 64.0 / 16, 1e-5);
  EXPECT_DOUBLE_EQ(c.fraction_over_8, 0.25);  // still one pixel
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
  EXPECT_THROW(compare_images(decoded_channels(a, 3), decoded_channels(a, 4)), Error);
  Image tall = a;
  tall.width = 2;
  tall.height = 2;
  EXPECT_THROW(compare_images(decoded_channels(a, 3), decoded_channels(tall, 3)), Error);
}

}  // namespace
}  // namespace glint
