#include "server/image_cache.h"

namespace glint {

std::shared_ptr<const CachedImage> ImageCache::find(const std::string& key, bool counted) {
  std::lock_guard lock(mutex_);
  std::shared_ptr<const CachedImage>* image = images_.find(key);
  if (counted) ++(image ? hits_ : misses_);
  return image ? *image : nullptr;
}

void ImageCache::insert(const std::string& key, std::shared_ptr<const CachedImage> image) {
  if (!image) return;
  const std::size_t size = image->bytes.size();
  std::lock_guard lock(mutex_);
  images_.insert(key, std::move(image), size);
}

std::size_t ImageCache::bytes() const {
  std::lock_guard lock(mutex_);
  return images_.bytes();
}

std::size_t ImageCache::entries() const {
  std::lock_guard lock(mutex_);
  return images_.entries();
}

std::uint64_t ImageCache::hits() const {
  std::lock_guard lock(mutex_);
  return hits_;
}

std::uint64_t ImageCache::misses() const {
  std::lock_guard lock(mutex_);
  return misses_;
}

}  // namespace glint
