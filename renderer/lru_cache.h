// One least-recently-used cache bounded in bytes, for every cache glint keeps:
// GL programs, meshes and framebuffers (renderer/) and encoded images
// (server/image_cache.h). Each entry carries the bytes its owner estimates it
// holds (GPU or CPU memory); inserting evicts from the least recently used
// end until the total fits the budget. An entry larger than the whole budget
// is not kept. `on_evict` releases what an entry owns (GL names) when it
// leaves: evicted, replaced, refused, cleared or destroyed.
//
// Not thread-safe: a GL cache lives on its context's thread; ImageCache
// holds a mutex around it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <unordered_map>
#include <utility>
#include <vector>

namespace glint {

template <class Key, class Value, class Hash = std::hash<Key>>
class LruCache {
 public:
  using OnEvict = std::function<void(Value&)>;

  explicit LruCache(std::size_t max_bytes, OnEvict on_evict = nullptr)
      : max_bytes_(max_bytes), on_evict_(std::move(on_evict)) {}
  ~LruCache() { clear(); }
  LruCache(const LruCache&) = delete;
  LruCache& operator=(const LruCache&) = delete;

  // The entry, now the most recently used; nullptr on a miss.
  Value* find(const Key& key) {
    auto it = index_.find(key);
    if (it == index_.end()) return nullptr;
    entries_.splice(entries_.begin(), entries_, it->second);
    return &it->second->value;
  }

  // Keeps `value` under `key` (replacing what it held) as the most recently
  // used, evicting least recently used entries until `bytes` fits. Returns
  // the kept value, or nullptr when `bytes` is over the whole budget: the
  // value is then released at once and nothing else is evicted.
  Value* insert(const Key& key, Value value, std::size_t bytes) {
    erase(key);
    if (bytes > max_bytes_) {
      release(value);
      return nullptr;
    }
    evict_to(max_bytes_ - bytes);
    entries_.push_front(Entry{key, std::move(value), bytes});
    index_[key] = entries_.begin();
    bytes_ += bytes;
    return &entries_.front().value;
  }

  bool erase(const Key& key) {
    auto it = index_.find(key);
    if (it == index_.end()) return false;
    bytes_ -= it->second->bytes;
    release(it->second->value);
    entries_.erase(it->second);
    index_.erase(it);
    return true;
  }

  void clear() {
    for (Entry& entry : entries_) release(entry.value);
    entries_.clear();
    index_.clear();
    bytes_ = 0;
  }

  std::size_t bytes() const { return bytes_; }
  std::size_t entries() const { return index_.size(); }
  std::size_t max_bytes() const { return max_bytes_; }
  std::uint64_t evictions() const { return evictions_; }
  // Most recently used first.
  std::vector<Key> keys() const {
    std::vector<Key> keys;
    for (const Entry& entry : entries_) keys.push_back(entry.key);
    return keys;
  }

 private:
  struct Entry {
    Key key;
    Value value;
    std::size_t bytes;
  };

  void release(Value& value) {
    if (on_evict_) on_evict_(value);
  }

  void evict_to(std::size_t budget) {
    while (bytes_ > budget && !entries_.empty()) {
      Entry& last = entries_.back();
      bytes_ -= last.bytes;
      release(last.value);
      index_.erase(last.key);
      entries_.pop_back();
      ++evictions_;
    }
  }

  const std::size_t max_bytes_;
  OnEvict on_evict_;
  std::list<Entry> entries_;  // most recently used first
  std::unordered_map<Key, typename std::list<Entry>::iterator, Hash> index_;
  std::size_t bytes_ = 0;
  std::uint64_t evictions_ = 0;
};

}  // namespace glint
