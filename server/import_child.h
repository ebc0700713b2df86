// A model import (Assimp on untrusted bytes) in a child process of the render
// worker, held to a memory budget: Assimp needs up to ~18x a file's bytes
// (1.2 GB for a 64 MiB OBJ, docs/MODELS.md), more than a replica can give
// twice. The child's data segment (heap and private mappings, RLIMIT_DATA)
// may grow by at most `max_memory` bytes; past it the import is refused with
// 422 import_memory_exceeded. A crash in the importer costs the child only:
// the worker answers import_crashed and keeps its GL context. The child
// stores the model itself (ModelStore writes are atomic renames), so only
// the small JSON answer comes back through a socket.
#pragma once

#include <cstdint>

#include "renderer/model_store.h"
#include "server/protocol.h"

namespace glint {

inline constexpr std::int64_t kDefaultMaxImportMemory = std::int64_t{2} << 30;  // 2 GiB

// The answer the worker sends: `image` holds {"model": info} or
// {"problem": {"code", "message"}}; status too_late past the request's
// deadline (the child is killed). Never throws.
protocol::RenderResponse import_in_child(ModelStore* store, const protocol::ImportRequest& request,
                                         std::int64_t max_memory);

}  // namespace glint
