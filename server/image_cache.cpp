#include "server/image_cache.h"

namespace glint {

std::shared_ptr<const CachedImage> ImageCache::find(const std::string& key, bool counted) {
  std::lock_guard lock(mutex_);
  auto it = index_.find(key);
  if (it == index_.end()) {
    if (counted) ++misses_;
    return nullptr;
  }
  if (counted) ++hits_;
  recency_.splice(recency_.begin(), recency_, it->second);
  return it->second->second;
}

void ImageCache::insert(const std::string& key, std::shared_ptr<const CachedImage> image) {
  if (!image) return;
  std::size_t size = image->bytes.size();
  std::lock_guard lock(mutex_);
  if (auto it = index_.find(key); it != index_.end()) {
    bytes_ -= it->second->second->bytes.size();
    recency_.erase(it->second);
    index_.erase(it);
  }
  if (size > max_bytes_) return;
  evict_to(max_bytes_ - size);
  recency_.emplace_front(key, std::move(image));
  index_[key] = recency_.begin();
  bytes_ += size;
}

void ImageCache::evict_to(std::size_t budget) {
  while (bytes_ > budget && !recency_.empty()) {
    bytes_ -= recency_.back().second->bytes.size();
    index_.erase(recency_.back().first);
    recency_.pop_back();
  }
}

std::size_t ImageCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

std::size_t ImageCache::entries() const {
  std::lock_guard lock(mutex_);
  return index_.size();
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
