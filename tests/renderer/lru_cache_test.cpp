// renderer/lru_cache.h: the one LRU of programs, meshes, framebuffers and
// images. Eviction order, byte accounting and release are what these pin.
#include "renderer/lru_cache.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace glint {
namespace {

using Cache = LruCache<std::string, int>;
using Keys = std::vector<std::string>;

TEST(LruCache, EvictsLeastRecentlyUsedFirstUntilTheBytesFit) {
  std::vector<int> released;
  Cache cache(10, [&](int& value) { released.push_back(value); });
  cache.insert("a", 1, 4);
  cache.insert("b", 2, 4);
  EXPECT_EQ(cache.keys(), (Keys{"b", "a"}));
  ASSERT_NE(cache.find("a"), nullptr);  // a is now the most recent
  EXPECT_EQ(cache.keys(), (Keys{"a", "b"}));
  cache.insert("c", 3, 4);  // 12 > 10: b (least recent) goes
  EXPECT_EQ(cache.keys(), (Keys{"c", "a"}));
  EXPECT_EQ(released, (std::vector<int>{2}));
  EXPECT_EQ(cache.bytes(), 8u);
  EXPECT_EQ(cache.evictions(), 1u);
  cache.insert("d", 4, 9);  // needs 9 of 10: both go, oldest first
  EXPECT_EQ(cache.keys(), (Keys{"d"}));
  EXPECT_EQ(released, (std::vector<int>{2, 1, 3}));
  EXPECT_EQ(cache.bytes(), 9u);
}

TEST(LruCache, AValueOverTheWholeBudgetIsReleasedAtOnceAndEvictsNothing) {
  std::vector<int> released;
  Cache cache(10, [&](int& value) { released.push_back(value); });
  cache.insert("a", 1, 6);
  EXPECT_EQ(cache.insert("huge", 2, 11), nullptr);
  EXPECT_EQ(released, (std::vector<int>{2}));
  EXPECT_EQ(cache.keys(), (Keys{"a"}));
  EXPECT_EQ(cache.bytes(), 6u);
  ASSERT_NE(cache.insert("exact", 3, 10), nullptr);  // exactly the budget is kept
  EXPECT_EQ(cache.keys(), (Keys{"exact"}));
}

TEST(LruCache, ReinsertReplacesReleasesTheOldValueAndKeepsBytesRight) {
  std::vector<int> released;
  Cache cache(100, [&](int& value) { released.push_back(value); });
  cache.insert("a", 1, 30);
  cache.insert("b", 2, 30);
  cache.insert("a", 3, 50);
  EXPECT_EQ(cache.bytes(), 80u);
  EXPECT_EQ(cache.entries(), 2u);
  EXPECT_EQ(*cache.find("a"), 3);
  EXPECT_EQ(released, (std::vector<int>{1}));
  EXPECT_EQ(cache.keys(), (Keys{"a", "b"}));
}

TEST(LruCache, ZeroBudgetKeepsNothingAndDestructionReleasesEverything) {
  std::vector<int> released;
  {
    Cache none(0, [&](int& value) { released.push_back(value); });
    EXPECT_EQ(none.insert("a", 1, 1), nullptr);
    EXPECT_EQ(none.find("a"), nullptr);
    Cache some(100, [&](int& value) { released.push_back(value); });
    some.insert("b", 2, 1);
    some.insert("c", 3, 1);
  }
  EXPECT_EQ(released.size(), 3u);
}

TEST(LruCache, EraseAndClearReleaseAndZeroTheBytes) {
  int releases = 0;
  Cache cache(100, [&](int&) { ++releases; });
  cache.insert("a", 1, 10);
  cache.insert("b", 2, 20);
  EXPECT_TRUE(cache.erase("a"));
  EXPECT_FALSE(cache.erase("a"));
  EXPECT_EQ(cache.bytes(), 20u);
  cache.clear();
  EXPECT_EQ(cache.bytes(), 0u);
  EXPECT_EQ(cache.entries(), 0u);
  EXPECT_EQ(releases, 2);
}

}  // namespace
}  // namespace glint
