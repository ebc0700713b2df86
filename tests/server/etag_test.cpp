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

TEST(ImageEtag, StrongQuotedAndKeyedOnTheCanonicalScene) {
  std::string tag = image_etag("{\"width\":512}");
  ASSERT_EQ(tag.size(), 34u);
  EXPECT_EQ(tag.front(), '"');
  EXPECT_EQ(tag.back(), '"');
  for (char c : tag.substr(1, 32)) EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c)) && !std::isupper(c));
  EXPECT_EQ(tag, image_etag("{\"width\":512}"));
  EXPECT_NE(tag, image_etag("{\"width\":513}"));
  EXPECT_NE(image_etag("{\"pngCompression\":1}"), image_etag("{\"pngCompression\":9}"));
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
