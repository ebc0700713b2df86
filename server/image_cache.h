// A bounded in-memory cache of encoded images, least recently used first out,
// bounded by the bytes it holds (renderer/lru_cache.h). Keys are ETags
// (server/etag.h), so equivalent scenes share an entry. Thread-safe.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "renderer/lru_cache.h"

namespace glint {

struct CachedImage {
  std::vector<std::uint8_t> bytes;
  std::string mime_type;
  std::int64_t triangles = 0;
};

class ImageCache {
 public:
  explicit ImageCache(std::size_t max_bytes) : images_(max_bytes) {}

  // nullptr on a miss; counts the hit or miss unless told not to (a second
  // look for the same request).
  std::shared_ptr<const CachedImage> find(const std::string& key, bool counted = true);
  // An image larger than the whole budget is not kept.
  void insert(const std::string& key, std::shared_ptr<const CachedImage> image);

  std::size_t bytes() const;
  std::size_t entries() const;
  std::size_t max_bytes() const { return images_.max_bytes(); }
  std::uint64_t hits() const;
  std::uint64_t misses() const;

 private:
  mutable std::mutex mutex_;
  LruCache<std::string, std::shared_ptr<const CachedImage>> images_;
  std::uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace glint
