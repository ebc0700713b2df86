// SHA-256 (FIPS 180-4) by OpenSSL's libcrypto, for every content key that
// must not collide on purpose: image ETags (server/etag.h) and the mesh
// cache's key of a mesh's arrays (renderer/mesh_cache.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace glint {

using Sha256Digest = std::array<std::uint8_t, 32>;

// Incremental: update() with each part, then digest(). Throws glint::Error
// if libcrypto fails (it does not for SHA-256 short of running out of memory).
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  Sha256& update(const void* data, std::size_t size);
  Sha256& update(std::string_view bytes) { return update(bytes.data(), bytes.size()); }
  Sha256Digest digest();  // once

 private:
  void* context_;  // EVP_MD_CTX
};

Sha256Digest sha256(std::string_view bytes);
std::string to_hex(const std::uint8_t* bytes, std::size_t count);

}  // namespace glint
