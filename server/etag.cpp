#include "server/etag.h"

#include "renderer/sha256.h"
#include "server/version.h"

namespace glint {
namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

}  // namespace

std::string renderer_identity(const GlInfo& gl) { return gl.gl_renderer + "\n" + gl.gl_version; }

std::string image_etag(std::string_view canonical_scene, std::string_view identity) {
  // Each part length-prefixed, so no two (scene, identity) pairs hash the
  // same bytes.
  Sha256 hash;
  for (std::string_view part : {canonical_scene, std::string_view(kVersion), identity}) {
    const std::string length = std::to_string(part.size()) + ":";
    hash.update(length).update(part);
  }
  const Sha256Digest digest = hash.digest();
  // Appended, not `"\"" + to_hex(...) + "\""`: GCC 12 at -O2 reports a false
  // -Wrestrict on operator+(const char*, std::string&&).
  std::string tag;
  tag.reserve(34);
  tag += '"';
  tag += to_hex(digest.data(), 16);
  tag += '"';
  return tag;
}

bool if_none_match_matches(std::string_view header, std::string_view etag) {
  auto opaque = [](std::string_view tag) {
    tag = trim(tag);
    if (tag.substr(0, 2) == "W/") tag.remove_prefix(2);
    return tag;
  };
  std::string_view wanted = opaque(etag);
  while (!header.empty()) {
    std::size_t comma = header.find(',');
    std::string_view item = opaque(header.substr(0, comma));
    if (item == "*" || item == wanted) return true;
    if (comma == std::string_view::npos) break;
    header.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace glint
