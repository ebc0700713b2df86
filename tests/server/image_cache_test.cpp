#include "server/image_cache.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

std::shared_ptr<const CachedImage> image_of(std::size_t size, std::uint8_t fill = 1) {
  auto image = std::make_shared<CachedImage>();
  image->bytes.assign(size, fill);
  image->mime_type = "image/png";
  return image;
}

TEST(ImageCache, MissThenHitCountsBoth) {
  ImageCache cache(1000);
  EXPECT_EQ(cache.find("a"), nullptr);
  cache.insert("a", image_of(10, 7));
  auto found = cache.find("a");
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->bytes, std::vector<std::uint8_t>(10, 7));
  EXPECT_EQ(cache.hits(), 1u);
  EXPECT_EQ(cache.misses(), 1u);
}

TEST(ImageCache, ASecondLookUncounted) {
  ImageCache cache(1000);
  EXPECT_EQ(cache.find("a", false), nullptr);
  cache.insert("a", image_of(10));
  EXPECT_NE(cache.find("a", false), nullptr);
  EXPECT_EQ(cache.hits(), 0u);
  EXPECT_EQ(cache.misses(), 0u);
}

TEST(ImageCache, EvictsLeastRecentlyUsedByBytes) {
  ImageCache cache(300);
  cache.insert("a", image_of(100));
  cache.insert("b", image_of(100));
  cache.insert("c", image_of(100));
  ASSERT_NE(cache.find("a"), nullptr);  // a is now the most recent; b the least
  cache.insert("d", image_of(100));
  EXPECT_EQ(cache.find("b"), nullptr);
  EXPECT_NE(cache.find("a"), nullptr);
  EXPECT_NE(cache.find("c"), nullptr);
  EXPECT_NE(cache.find("d"), nullptr);
  EXPECT_EQ(cache.bytes(), 300u);
  EXPECT_EQ(cache.entries(), 3u);
}

TEST(ImageCache, OneLargeImageEvictsSeveralSmallOnes) {
  ImageCache cache(300);
  for (const char* key : {"a", "b", "c"}) cache.insert(key, image_of(100));
  cache.insert("big", image_of(250));
  EXPECT_EQ(cache.entries(), 1u);
  EXPECT_EQ(cache.bytes(), 250u);
}

TEST(ImageCache, ImageOverTheBudgetIsNotKept) {
  ImageCache cache(100);
  cache.insert("a", image_of(50));
  cache.insert("huge", image_of(101));
  EXPECT_EQ(cache.find("huge"), nullptr);
  EXPECT_NE(cache.find("a"), nullptr);  // and nothing was evicted for it
}

TEST(ImageCache, ZeroBudgetKeepsNothing) {
  ImageCache cache(0);
  cache.insert("a", image_of(1));
  EXPECT_EQ(cache.entries(), 0u);
}

TEST(ImageCache, ReinsertReplacesAndKeepsBytesRight) {
  ImageCache cache(1000);
  cache.insert("a", image_of(100, 1));
  cache.insert("a", image_of(40, 2));
  EXPECT_EQ(cache.bytes(), 40u);
  EXPECT_EQ(cache.entries(), 1u);
  EXPECT_EQ(cache.find("a")->bytes.front(), 2);
}

TEST(ImageCache, HeldImageOutlivesEviction) {
  ImageCache cache(100);
  cache.insert("a", image_of(100, 9));
  auto held = cache.find("a");
  cache.insert("b", image_of(100));
  EXPECT_EQ(cache.find("a"), nullptr);
  EXPECT_EQ(held->bytes, std::vector<std::uint8_t>(100, 9));  // a response still sending it is safe
}

}  // namespace
}  // namespace glint
