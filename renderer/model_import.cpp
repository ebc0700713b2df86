#include "renderer/model_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>

#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "renderer/shapes.h"

namespace glint {
namespace {

constexpr std::string_view kFormatNames[] = {"obj", "ply", "stl", "off", "gltf", "glb"};

bool starts_with_nocase(std::string_view text, std::string_view prefix) {
  if (text.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(text[i])) != prefix[i]) return false;
  return true;
}

std::string_view skip_space(std::string_view text) {
  std::size_t i = 0;
  // A UTF-8 byte-order mark, then white space.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  return text.substr(i);
}

// An 80-byte header, a u32 triangle count, 50 bytes per triangle.
bool is_binary_stl(std::string_view bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);  // little-endian on every platform glint runs on
  return bytes.size() == 84 + std::uint64_t{count} * 50;
}

// OBJ has no magic: a line starting with "v ", "f ", "o ", "g ", "#" or "mtllib".
bool looks_like_obj(std::string_view text) {
  for (std::string_view prefix : {"v ", "f ", "o ", "g ", "#", "mtllib", "vn ", "vt "})
    if (text.substr(0, prefix.size()) == prefix) return true;
  return false;
}

ModelImport failed(ModelFormat format, std::string code, std::string message) {
  ModelImport result;
  result.format = format;
  result.code = std::move(code);
  result.message = std::move(message);
  return result;
}

bool finite(const aiVector3D& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Area-weighted normals, exactly as a scene's mesh without normals gets
// them (renderer/shapes.cpp user_mesh, through tessellate()).
std::vector<float> contract_normals(const std::vector<float>& positions,
                                    const std::vector<std::uint32_t>& indices) {
  Shape shape = default_shape(ShapeKind::mesh);
  shape.positions.assign(positions.begin(), positions.end());
  shape.indices = indices;
  return tessellate(shape).normals;
}

// One mesh's triangles appended to the model: positions already in model
// space (aiProcess_PreTransformVertices applied every node's transform).
std::string append_mesh(const aiMesh& in, bool file_normals, ModelMesh& out) {
  const auto base = static_cast<std::uint32_t>(out.positions.size() / 3);
  std::vector<float> positions, normals;
  std::vector<std::uint32_t> indices;
  positions.reserve(std::size_t{in.mNumVertices} * 3);
  for (unsigned v = 0; v < in.mNumVertices; ++v) {
    if (!finite(in.mVertices[v])) return "a vertex position is not finite";
    positions.insert(positions.end(), {in.mVertices[v].x, in.mVertices[v].y, in.mVertices[v].z});
    if (!file_normals) continue;
    const aiVector3D& n = in.mNormals[v];
    // A zero or non-finite normal would be NaN once normalized (glTF's
    // BoxBadNormals): the whole mesh gets the contract's normals instead.
    if (!finite(n) || (n.x == 0 && n.y == 0 && n.z == 0)) file_normals = false;
    normals.insert(normals.end(), {n.x, n.y, n.z});
  }
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines: nothing to light
    for (unsigned k = 0; k < 3; ++k) {
      if (face.mIndices[k] >= in.mNumVertices) return "a face names a vertex past the mesh's count";
      indices.push_back(face.mIndices[k]);
    }
  }
  if (!file_normals) normals = contract_normals(positions, indices);
  for (std::uint32_t& index : indices) index += base;
  out.positions.insert(out.positions.end(), positions.begin(), positions.end());
  out.normals.insert(out.normals.end(), normals.begin(), normals.end());
  out.indices.insert(out.indices.end(), indices.begin(), indices.end());
  return {};
}

unsigned post_processing(ModelFormat format) {
  unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                   aiProcess_PreTransformVertices | aiProcess_SortByPType |
                   aiProcess_ValidateDataStructure;
  // STL's normals are facet normals, one per triangle: kept, they would split
  // every vertex and make every model faceted. Dropped, vertices join by
  // position and get the contract's area-weighted normals, as OFF's do.
  if (format == ModelFormat::stl) flags |= aiProcess_RemoveComponent;
  return flags;
}

ModelImport import_checked(std::string_view bytes, ModelFormat format, const ModelImportLimits& limits) {
  Assimp::Importer importer;
  // Reads the buffer and nothing else: no other file can be opened (a null
  // fallback IO system), so an OBJ's mtllib or a glTF's "uri" finds nothing.
  importer.SetIOHandler(new Assimp::MemoryIOSystem(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                                   bytes.size(), nullptr));
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
  const std::string name = std::string(AI_MEMORYIO_MAGIC_FILENAME) + "." + std::string(format_name(format));
  const aiScene* scene = importer.ReadFile(name.c_str(), post_processing(format));
  if (scene == nullptr) {
    std::string error = importer.GetErrorString();
    if (error.find("referenced file") != std::string::npos)
      error += " (only the uploaded file is read: embed a glTF's buffers as data: URIs, or send the .glb)";
    return failed(format, "invalid_model",
                  "the " + std::string(format_name(format)) + " importer refused the file: " + error);
  }
  std::int64_t vertices = 0, triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    vertices += mesh.mNumVertices;
    triangles += mesh.mNumFaces;
  }
  if (vertices > limits.max_vertices)
    return failed(format, "too_many_vertices",
                  "expected at most " + std::to_string(limits.max_vertices) + " vertices (this server's limit), got " +
                      std::to_string(vertices));
  if (triangles > limits.max_triangles)
    return failed(format, "too_many_triangles",
                  "expected at most " + std::to_string(limits.max_triangles) +
                      " triangles (this server's limit), got " + std::to_string(triangles));
  if (vertices > std::int64_t{std::numeric_limits<std::uint32_t>::max()})
    return failed(format, "too_many_vertices", "expected fewer than 2^32 vertices");
  ModelMesh out;
  out.positions.reserve(static_cast<std::size_t>(vertices) * 3);
  out.normals.reserve(static_cast<std::size_t>(vertices) * 3);
  out.indices.reserve(static_cast<std::size_t>(triangles) * 3);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    if (std::string error = append_mesh(mesh, mesh.HasNormals(), out); !error.empty())
      return failed(format, "invalid_model", error);
  }
  if (out.indices.empty())
    return failed(format, "no_triangles",
                  "expected a file with at least one triangle (points and lines are not drawn), got none");
  ModelImport result;
  result.format = format;
  result.mesh = std::move(out);
  return result;
}

}  // namespace

std::string_view format_name(ModelFormat format) { return kFormatNames[static_cast<std::size_t>(format)]; }

std::string format_names() {
  std::string text;
  for (std::string_view name : kFormatNames) text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

std::optional<ModelFormat> format_from_name(std::string_view name) {
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (const std::size_t semicolon = lower.find(';'); semicolon != std::string::npos) lower.resize(semicolon);
  while (!lower.empty() && lower.back() == ' ') lower.pop_back();
  if (lower.starts_with(".")) lower.erase(0, 1);
  if (lower.starts_with("model/")) lower.erase(0, 6);
  if (lower == "gltf+json") return ModelFormat::gltf;
  if (lower == "gltf-binary") return ModelFormat::glb;
  if (lower == "x-ply" || lower == "vnd.ply") return ModelFormat::ply;
  if (lower == "application/sla" || lower == "x.stl-binary" || lower == "x.stl-ascii") return ModelFormat::stl;
  for (std::size_t i = 0; i < std::size(kFormatNames); ++i)
    if (lower == kFormatNames[i]) return static_cast<ModelFormat>(i);
  return std::nullopt;
}

std::optional<ModelFormat> sniff_format(std::string_view bytes) {
  if (bytes.substr(0, 4) == "glTF") return ModelFormat::glb;
  if (is_binary_stl(bytes)) return ModelFormat::stl;
  const std::string_view text = skip_space(bytes);
  if (text.substr(0, 3) == "ply") return ModelFormat::ply;
  for (std::string_view magic : {"off", "coff", "noff", "cnoff", "stoff"})
    if (starts_with_nocase(text, magic) &&
        (text.size() == magic.size() || std::isspace(static_cast<unsigned char>(text[magic.size()]))))
      return ModelFormat::off;
  if (starts_with_nocase(text, "solid")) return ModelFormat::stl;
  if (text.substr(0, 1) == "{") return ModelFormat::gltf;
  if (looks_like_obj(text)) return ModelFormat::obj;
  return std::nullopt;
}

ModelImport import_model(std::string_view bytes, std::optional<ModelFormat> format, const ModelImportLimits& limits) {
  if (!format) format = sniff_format(bytes);
  if (!format)
    return failed(ModelFormat::obj, "unsupported_format",
                  "expected a file of a known format (" + format_names() +
                      "): give it as Content-Type, ?format= or a file name ending, or send a file whose first "
                      "bytes say it; these say none of them");
  try {
    return import_checked(bytes, *format, limits);
  } catch (const std::exception& error) {  // Assimp throws DeadlyImportError through some paths
    return failed(*format, "invalid_model", std::string("the importer failed: ") + error.what());
  } catch (...) {
    return failed(*format, "invalid_model", "the importer failed");
  }
}

void mesh_bounds(const ModelMesh& mesh, glm::dvec3& bounds_min, glm::dvec3& bounds_max) {
  bounds_min = bounds_max = glm::dvec3(0);
  for (std::size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
    const glm::dvec3 p(mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]);
    bounds_min = i == 0 ? p : glm::min(bounds_min, p);
    bounds_max = i == 0 ? p : glm::max(bounds_max, p);
  }
}

}  // namespace glint
