// Process-wide glibc malloc settings for a process that renders repeatedly.
//
// glibc returns freed multi-MB blocks (image buffers, the encoder's, Mesa's
// per-frame bins) to the kernel, so every render page-faults them in again:
// at 1024x1024 that cost ~40 ms a request (docs/PERFORMANCE.md). Keeping
// freed memory makes repeated renders pay for it once. Render workers and the
// HTTP process (which receives every PNG) call this at start-up; so do
// glint_sweep and glint_bench, so that they measure what a worker does.
//
// The cost is bounded (issue 11): blocks under kMmapThreshold (32 MiB: a
// 2048x2048 RGBA8 image is 16 MiB) come from the heap and are reused; larger
// ones are mapped and returned to the kernel when freed; a heap keeps at most
// kTrimThreshold (64 MiB) free at its top, and there are at most kArenas
// heaps, so freed memory kept is about kArenas x kTrimThreshold at worst.
#pragma once

#include <cstddef>

namespace glint {

inline constexpr std::size_t kMmapThreshold = std::size_t{32} << 20;
inline constexpr std::size_t kTrimThreshold = std::size_t{64} << 20;
inline constexpr int kArenas = 2;

void keep_freed_memory();

}  // namespace glint
