// The bundled models' meshes (api/bundled_models.h): imported from the
// embedded file on first use in this process and kept, so a scene naming a
// bundled model draws with no store, no upload and no flag. The files are
// glint's own, compiled in: trusted as the code is, unlike uploads.
#pragma once

#include <optional>
#include <string>

#include "renderer/model_import.h"

namespace glint {

// The mesh of the bundled model of that id, or nullopt for an id that is not
// bundled (or whose embedded file does not import: a test keeps them whole).
std::optional<ModelMesh> bundled_mesh(const std::string& id);

}  // namespace glint
