#include "renderer/sha256.h"

#include <openssl/evp.h>

#include "renderer/error.h"

namespace glint {
namespace {

EVP_MD_CTX* as_context(void* context) { return static_cast<EVP_MD_CTX*>(context); }

}  // namespace

Sha256::Sha256() : context_(EVP_MD_CTX_new()) {
  if (context_ == nullptr) throw Error("SHA-256: EVP_MD_CTX_new failed");
  if (EVP_DigestInit_ex(as_context(context_), EVP_sha256(), nullptr) != 1) {
    EVP_MD_CTX_free(as_context(context_));
    throw Error("SHA-256: EVP_DigestInit_ex failed");
  }
}

Sha256::~Sha256() { EVP_MD_CTX_free(as_context(context_)); }

Sha256& Sha256::update(const void* data, std::size_t size) {
  if (size > 0 && EVP_DigestUpdate(as_context(context_), data, size) != 1)
    throw Error("SHA-256: EVP_DigestUpdate failed");
  return *this;
}

Sha256Digest Sha256::digest() {
  Sha256Digest out{};
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(as_context(context_), out.data(), &length) != 1 || length != out.size())
    throw Error("SHA-256: EVP_DigestFinal_ex failed");
  return out;
}

Sha256Digest sha256(std::string_view bytes) { return Sha256().update(bytes).digest(); }

std::string to_hex(const std::uint8_t* bytes, std::size_t count) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(count * 2);
  for (std::size_t i = 0; i < count; ++i) {
    hex.push_back(kDigits[bytes[i] >> 4]);
    hex.push_back(kDigits[bytes[i] & 15]);
  }
  return hex;
}

}  // namespace glint
