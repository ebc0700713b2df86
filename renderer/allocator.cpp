#include "renderer/allocator.h"

#include <malloc.h>

namespace glint {

void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 128 << 20);  // blocks under 128 MiB come from the heap
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // and the heap keeps up to 512 MiB free
}

}  // namespace glint
