#include "renderer/model_store.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "api/bundled_models.h"
#include "renderer/bundled_meshes.h"
#include "renderer/error.h"
#include "renderer/sha256.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

constexpr char kMeshMagic[8] = {'G', 'L', 'M', 'E', 'S', 'H', '1', '\n'};
constexpr std::string_view kIdPrefix = "sha256:";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Written under a name no other process uses, then renamed over the final one.
void write_file_atomically(const std::string& path, std::string_view bytes) {
  static std::atomic<unsigned> counter{0};
  const std::string temporary = path + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw Error("writing " + temporary + " failed: " + std::strerror(errno));
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw Error("renaming " + temporary + " to " + path + " failed: " + reason);
  }
}

void touch(const std::string& path) { ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0); }

template <class T>
void append(std::string& out, const std::vector<T>& values) {
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

std::string encode_mesh(const ModelMesh& mesh) {
  std::string out(kMeshMagic, sizeof kMeshMagic);
  const std::uint64_t counts[3] = {mesh.positions.size(), mesh.normals.size(), mesh.indices.size()};
  out.append(reinterpret_cast<const char*>(counts), sizeof counts);
  append(out, mesh.positions);
  append(out, mesh.normals);
  append(out, mesh.indices);
  return out;
}

template <class T>
bool take(std::string_view& bytes, std::uint64_t count, std::vector<T>& out) {
  if (count > bytes.size() / sizeof(T)) return false;
  out.resize(count);
  std::memcpy(out.data(), bytes.data(), count * sizeof(T));
  bytes.remove_prefix(count * sizeof(T));
  return true;
}

// nullopt for anything but a whole, consistent mesh (the file is ours, but a
// disk or a truncating copy is not).
std::optional<ModelMesh> decode_mesh(std::string_view bytes) {
  std::uint64_t counts[3];
  if (bytes.size() < sizeof kMeshMagic + sizeof counts || bytes.substr(0, sizeof kMeshMagic) != std::string_view(kMeshMagic, sizeof kMeshMagic))
    return std::nullopt;
  std::memcpy(counts, bytes.data() + sizeof kMeshMagic, sizeof counts);
  bytes.remove_prefix(sizeof kMeshMagic + sizeof counts);
  ModelMesh mesh;
  if (!take(bytes, counts[0], mesh.positions) || !take(bytes, counts[1], mesh.normals) ||
      !take(bytes, counts[2], mesh.indices) || !bytes.empty())
    return std::nullopt;
  if (mesh.positions.size() % 3 != 0 || mesh.indices.size() % 3 != 0 ||
      (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()))
    return std::nullopt;
  const std::uint64_t vertices = mesh.positions.size() / 3;
  for (std::uint32_t index : mesh.indices)
    if (index >= vertices) return std::nullopt;
  return mesh;
}

std::int64_t file_size(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 ? static_cast<std::int64_t>(info.st_size) : 0;
}

struct Entry {
  std::string id;
  std::int64_t bytes = 0;
  struct timespec used {};
};

bool newer(const Entry& a, const Entry& b) {
  if (a.used.tv_sec != b.used.tv_sec) return a.used.tv_sec > b.used.tv_sec;
  if (a.used.tv_nsec != b.used.tv_nsec) return a.used.tv_nsec > b.used.tv_nsec;
  return a.id < b.id;
}

}  // namespace

ModelStore::ModelStore(std::string directory, std::int64_t max_bytes)
    : directory_(std::move(directory)), max_bytes_(max_bytes) {
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error || !fs::is_directory(directory_))
    throw Error("the model directory " + directory_ + " cannot be made: " + error.message());
}

std::string ModelStore::default_directory() {
  if (const char* cache = std::getenv("XDG_CACHE_HOME"); cache != nullptr && cache[0] == '/')
    return std::string(cache) + "/glint/models";
  if (const char* home = std::getenv("HOME"); home != nullptr && home[0] == '/')
    return std::string(home) + "/.cache/glint/models";
  return "/tmp/glint-models";
}

std::string ModelStore::id_of(std::string_view file_bytes) {
  const Sha256Digest digest = sha256(file_bytes);
  return std::string(kIdPrefix) + to_hex(digest.data(), digest.size());
}

bool ModelStore::valid_id(std::string_view id) {
  if (id.size() != kIdPrefix.size() + 64 || id.substr(0, kIdPrefix.size()) != kIdPrefix) return false;
  return std::all_of(id.begin() + static_cast<std::ptrdiff_t>(kIdPrefix.size()), id.end(),
                     [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::string ModelStore::path(const std::string& id, std::string_view extension) const {
  return directory_ + "/" + id.substr(kIdPrefix.size()) + std::string(extension);
}

std::optional<ModelInfo> ModelStore::find(const std::string& id) const {
  if (!valid_id(id)) return std::nullopt;  // never a path outside the directory
  const std::string info_path = path(id, ".json");
  const nlohmann::json json = nlohmann::json::parse(read_file(info_path), nullptr, false);
  std::optional<ModelInfo> info = info_from_json(json);
  if (!info || info->id != id) return std::nullopt;
  touch(info_path);
  return info;
}

std::vector<ModelInfo> ModelStore::list() const {
  std::vector<Entry> entries;
  std::error_code error;
  for (const fs::directory_entry& file : fs::directory_iterator(directory_, error)) {
    const std::string name = file.path().filename().string();
    if (name.size() != 64 + 5 || !name.ends_with(".json")) continue;
    Entry entry{std::string(kIdPrefix) + name.substr(0, 64)};
    struct stat st {};
    if (!valid_id(entry.id) || ::stat(file.path().c_str(), &st) != 0) continue;
    entry.used = st.st_mtim;
    entries.push_back(entry);
  }
  std::sort(entries.begin(), entries.end(), newer);
  std::vector<ModelInfo> out;
  for (const Entry& entry : entries) {
    const nlohmann::json json = nlohmann::json::parse(read_file(path(entry.id, ".json")), nullptr, false);
    if (std::optional<ModelInfo> info = info_from_json(json); info && info->id == entry.id) out.push_back(*info);
  }
  return out;
}

bool ModelStore::remove(const std::string& id) {
  if (!valid_id(id)) return false;
  const bool existed = std::remove(path(id, ".json").c_str()) == 0;  // first: no longer complete
  std::remove(path(id, ".mesh").c_str());
  std::remove(path(id, ".orig").c_str());
  return existed;
}

ModelInfo ModelStore::put(std::string_view file_bytes, ModelFormat format, const ModelMesh& mesh) {
  const ModelInfo info = describe_model(id_of(file_bytes), file_bytes, format, mesh);
  write_file_atomically(path(info.id, ".orig"), file_bytes);
  write_file_atomically(path(info.id, ".mesh"), encode_mesh(mesh));
  write_file_atomically(path(info.id, ".json"), info_json(info).dump());
  return info;
}

std::optional<ModelMesh> ModelStore::load_mesh(const std::string& id) const {
  if (!valid_id(id) || !fs::exists(path(id, ".json"))) return std::nullopt;
  std::optional<ModelMesh> mesh = decode_mesh(read_file(path(id, ".mesh")));
  if (mesh) touch(path(id, ".json"));
  return mesh;
}

std::int64_t ModelStore::bytes() const {
  std::int64_t total = 0;
  for (const ModelInfo& info : list())
    for (std::string_view extension : {".orig", ".mesh", ".json"}) total += file_size(path(info.id, extension));
  return total;
}

int ModelStore::evict(const std::string& keep) {
  std::vector<Entry> entries;
  std::int64_t total = 0;
  for (const ModelInfo& info : list()) {  // most recently used first
    Entry entry{info.id};
    for (std::string_view extension : {".orig", ".mesh", ".json"}) entry.bytes += file_size(path(info.id, extension));
    total += entry.bytes;
    entries.push_back(entry);
  }
  int removed = 0;
  for (auto it = entries.rbegin(); it != entries.rend() && total > max_bytes_; ++it) {
    if (it->id == keep) continue;
    if (remove(it->id)) ++removed;
    total -= it->bytes;
  }
  return removed;
}

ModelInfo describe_model(const std::string& id, std::string_view file_bytes, ModelFormat format,
                         const ModelMesh& mesh) {
  ModelInfo info;
  info.id = id;
  info.format = std::string(format_name(format));
  info.vertices = mesh.vertex_count();
  info.triangles = mesh.triangle_count();
  mesh_bounds(mesh, info.bounds_min, info.bounds_max);
  info.file_bytes = static_cast<std::int64_t>(file_bytes.size());
  return info;
}

nlohmann::json info_json(const ModelInfo& info) {
  const auto vec = [](const glm::dvec3& v) { return nlohmann::json{v.x, v.y, v.z}; };
  return {{"id", info.id},
          {"format", info.format},
          {"vertices", info.vertices},
          {"triangles", info.triangles},
          {"bounds", {{"min", vec(info.bounds_min)}, {"max", vec(info.bounds_max)}}},
          {"fileBytes", info.file_bytes}};
}

namespace {

// fit's matrix (the model centred and scaled into the unit sphere) as the
// transform's last step, so it acts first, in model space.
void append_fit(Object& object, const glm::dvec3& bounds_min, const glm::dvec3& bounds_max) {
  const glm::dmat4 m = fit_matrix(bounds_min, bounds_max);
  TransformStep step;
  step.kind = TransformStep::Kind::matrix;
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) step.values[static_cast<std::size_t>(column * 4 + row)] = m[column][row];
  object.transform.push_back(step);
}

[[noreturn]] void no_longer_stored(const std::string& id) {
  throw Error("the model " + id + " is no longer stored (removed or evicted)");
}

}  // namespace

Shape model_mesh_shape(const ModelMesh& mesh) {
  Shape shape = default_shape(ShapeKind::mesh);
  shape.positions.assign(mesh.positions.begin(), mesh.positions.end());
  shape.normals.assign(mesh.normals.begin(), mesh.normals.end());
  shape.indices = mesh.indices;
  return shape;
}

Scene with_model_meshes(const Scene& scene, const ModelLoader& load) {
  Scene out = scene;
  for (Object& object : out.objects) {
    if (object.shape.kind != ShapeKind::model) continue;
    std::optional<ModelMesh> mesh = load ? load(object.shape.model) : std::nullopt;
    if (!mesh) mesh = bundled_mesh(object.shape.model);  // built in: never missing
    if (!mesh) no_longer_stored(object.shape.model);
    const bool fit = object.shape.fit;
    object.shape = model_mesh_shape(*mesh);
    if (!fit) continue;
    glm::dvec3 bounds_min, bounds_max;
    mesh_bounds(*mesh, bounds_min, bounds_max);
    append_fit(object, bounds_min, bounds_max);
  }
  return out;
}

Scene with_model_fits(const Scene& scene, const ModelCatalog* catalog) {
  Scene out = scene;
  for (Object& object : out.objects) {
    if (object.shape.kind != ShapeKind::model || !object.shape.fit) continue;
    std::optional<ModelInfo> info = catalog != nullptr ? catalog->find(object.shape.model) : std::nullopt;
    if (const BundledModel* bundled = info ? nullptr : find_bundled_model(object.shape.model)) info = bundled->info;
    if (!info) no_longer_stored(object.shape.model);
    append_fit(object, info->bounds_min, info->bounds_max);
    object.shape.fit = false;  // applied: with_model_meshes() must not apply it again
  }
  return out;
}

}  // namespace glint
