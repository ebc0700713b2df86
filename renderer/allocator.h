// Process-wide glibc malloc settings for a process that renders repeatedly.
//
// glibc returns freed multi-MB blocks (image buffers, the encoder's, Mesa's
// per-frame bins) to the kernel, so every render page-faults them in again:
// at 1024x1024 that cost ~40 ms a request (docs/PERFORMANCE.md). Keeping
// freed memory makes repeated renders pay for it once. Render workers and the
// HTTP process (which receives every PNG) call this at start-up; so do
// glint_sweep and glint_bench, so that they measure what a worker does. The cost: a process
// keeps up to 512 MiB of freed heap instead of returning it.
#pragma once

namespace glint {

void keep_freed_memory();

}  // namespace glint
