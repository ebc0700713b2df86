#include "renderer/allocator.h"

#include <malloc.h>

namespace glint {

void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThreshold));  // setting it also stops glibc raising it
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(kTrimThreshold));
  mallopt(M_ARENA_MAX, kArenas);  // the HTTP process's many threads share few heaps
}

}  // namespace glint
