// Process-wide glibc malloc settings for a process that renders repeatedly.
//
// glibc returns freed multi-MB blocks (image buffers, the encoder's, Mesa's
// per-frame bins) to the kernel, so every render page-faults them in again:
// at 1024x1024 that cost ~40 ms a request (docs/PERFORMANCE.md). Keeping
// freed memory makes repeated renders pay for it once. Render workers call
// this at start-up; so do the benchmarks, so that they measure what a worker
// does.
#pragma once

namespace glint {

void keep_freed_memory();

}  // namespace glint
