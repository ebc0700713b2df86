// Debian's assimp-testmodels (installed by ./setup.sh test, never committed):
// real model files no one here wrote. Tests that need them skip, saying why,
// when the package is absent.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace glint::test {

inline const std::string kAssimpModels = "/usr/share/assimp/models";

inline bool have_assimp_models() { return std::filesystem::is_directory(kAssimpModels + "/OBJ"); }

#define GLINT_SKIP_WITHOUT_ASSIMP_MODELS()                                                                  \
  if (!::glint::test::have_assimp_models())                                                                \
  GTEST_SKIP() << "assimp-testmodels is not installed (" << ::glint::test::kAssimpModels                   \
               << " missing): ./setup.sh test installs it"

inline std::string model_file(const std::string& relative) {
  std::ifstream in(kAssimpModels + "/" + relative, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace glint::test
