// `glint worker`: the render worker process that `glint serve` starts (one
// per core by default). Internal: not for users. It owns one glint::Renderer
// (its own EGL display and context), reads render requests from the
// socketpair end it inherits as fd 3, and answers each with the encoded image.
#pragma once

namespace glint {

inline constexpr int kWorkerFd = 3;

int run_worker_command(int argc, char** argv);

}  // namespace glint
