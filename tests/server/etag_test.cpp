#include "server/etag.h"

#include <cctype>

#include <gtest/gtest.h>

namespace glint {
namespace {

std::string sha256_hex(std::string_view text) {
  auto digest = sha256(text);
  return to_hex(digest.data(), digest.size());
}

TEST(Sha256, KnownVectors) {  // FIPS 180-4 examples and padding edges
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_EQ(sha256_hex(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sha256_hex(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST(Sha256, IncrementalEqualsOneShot) {
  const std::string text = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  Sha256 parts;
  parts.update(text.substr(0, 3)).update(text.substr(3, 50)).update(text.substr(53));
  EXPECT_EQ(parts.digest(), sha256(text));
}

const std::string kLlvmpipe = "llvmpipe (LLVM 15.0.6, 256 bits)\n4.5 (Core Profile) Mesa 22.3.6";
const std::string kGpu = "NVIDIA H100 80GB HBM3/PCIe/SSE2\n4.6.0 NVIDIA 550.54.15";

TEST(ImageEtag, StrongQuotedAndKeyedOnTheCanonicalScene) {
  std::string tag = image_etag("{\"width\":512}", kLlvmpipe);
  ASSERT_EQ(tag.size(), 34u);
  EXPECT_EQ(tag.front(), '"');
  EXPECT_EQ(tag.back(), '"');
  for (char c : tag.substr(1, 32)) EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c)) && !std::isupper(c));
  EXPECT_EQ(tag, image_etag("{\"width\":512}", kLlvmpipe));
  EXPECT_NE(tag, image_etag("{\"width\":513}", kLlvmpipe));
  EXPECT_NE(image_etag("{\"pngCompression\":1}", kLlvmpipe), image_etag("{\"pngCompression\":9}", kLlvmpipe));
}

TEST(ImageEtag, DifferentRendererIdentitiesNeverShareATag) {
  const std::string scene = "{\"width\":512}";
  EXPECT_NE(image_etag(scene, kLlvmpipe), image_etag(scene, kGpu));
  // The same driver at another version is another identity.
  EXPECT_NE(image_etag(scene, kLlvmpipe), image_etag(scene, kLlvmpipe + ".1"));
  // The parts are delimited: moving bytes between scene and identity changes the tag.
  EXPECT_NE(image_etag("ab", "c"), image_etag("a", "bc"));
}

TEST(ImageEtag, IdentityFromTheWorkersGlRendererAndVersion) {
  GlInfo a, b;
  a.gl_renderer = b.gl_renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
  a.gl_version = "4.5 (Core Profile) Mesa 22.3.6";
  b.gl_version = "4.5 (Core Profile) Mesa 23.0.0";
  EXPECT_EQ(renderer_identity(a), a.gl_renderer + "\n" + a.gl_version);
  EXPECT_NE(image_etag("{}", renderer_identity(a)), image_etag("{}", renderer_identity(b)));
  b.gl_version = a.gl_version;
  b.egl_vendor = "another";  // not part of the identity: the same pixels
  EXPECT_EQ(image_etag("{}", renderer_identity(a)), image_etag("{}", renderer_identity(b)));
}

TEST(IfNoneMatch, WeakComparisonListsAndStar) {
  const std::string tag = "\"0123456789abcdef0123456789abcdef\"";
  EXPECT_TRUE(if_none_match_matches(tag, tag));
  EXPECT_TRUE(if_none_match_matches("W/" + tag, tag));
  EXPECT_TRUE(if_none_match_matches("\"other\", " + tag, tag));
  EXPECT_TRUE(if_none_match_matches(" * ", tag));
  EXPECT_FALSE(if_none_match_matches("\"other\"", tag));
  EXPECT_FALSE(if_none_match_matches("", tag));
  EXPECT_FALSE(if_none_match_matches("0123456789abcdef0123456789abcdef", tag));  // unquoted is another tag
}

}  // namespace
}  // namespace glint
