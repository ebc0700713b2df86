#include "server/protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <thread>

#include "renderer/error.h"

namespace glint::protocol {
namespace {

struct SocketPair {
  SocketPair() { EXPECT_EQ(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds), 0); }
  ~SocketPair() {
    for (int fd : fds)
      if (fd >= 0) ::close(fd);
  }
  void close_end(int i) {
    ::close(fds[i]);
    fds[i] = -1;
  }
  int fds[2] = {-1, -1};
};

TEST(Protocol, HelloRoundTrip) {
  Hello hello;
  hello.pid = 4242;
  hello.ok = true;
  hello.gl.egl_platform = "surfaceless";
  hello.gl.gl_renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
  hello.gl.max_samples = 4;
  hello.gl.max_viewport_dims[1] = 16384;
  hello.gl_limits.max_pixels = 123456789012;
  Hello back = decode_hello(encode(hello));
  EXPECT_EQ(back.pid, 4242);
  EXPECT_TRUE(back.ok);
  EXPECT_EQ(back.gl.egl_platform, "surfaceless");
  EXPECT_EQ(back.gl.gl_renderer, hello.gl.gl_renderer);
  EXPECT_EQ(back.gl.max_samples, 4);
  EXPECT_EQ(back.gl.max_viewport_dims[1], 16384);
  EXPECT_EQ(back.gl_limits.max_pixels, 123456789012);
  EXPECT_EQ(back.gl_limits.max_triangles, Limits{}.max_triangles);
}

TEST(Protocol, RenderRequestAndResponseRoundTrip) {
  RenderRequest request{7, std::string("{\"width\":1}\0tail", 16), 1700000000123};
  RenderRequest request_back = decode_render_request(encode(request));
  EXPECT_EQ(request_back.id, 7u);
  EXPECT_EQ(request_back.scene_text, request.scene_text);  // embedded NUL survives
  EXPECT_EQ(request_back.deadline_unix_ms, 1700000000123);

  RenderResponse response;
  response.id = 7;
  response.status = RenderStatus::render_failed;
  response.error = "shader failed";
  response.triangles = 960;
  response.render_ms = 1.5;
  response.readback_ms = 0.04;
  response.encode_ms = 20.25;
  response.image = {0x89, 'P', 'N', 'G', 0, 255};
  RenderResponse back = decode_render_response(encode(response));
  EXPECT_EQ(back.id, 7u);
  EXPECT_EQ(back.status, RenderStatus::render_failed);
  EXPECT_EQ(back.error, "shader failed");
  EXPECT_EQ(back.triangles, 960);
  EXPECT_DOUBLE_EQ(back.render_ms, 1.5);
  EXPECT_DOUBLE_EQ(back.readback_ms, 0.04);
  EXPECT_DOUBLE_EQ(back.encode_ms, 20.25);
  EXPECT_EQ(back.image, response.image);
}

TEST(Protocol, TruncatedOrWrongMessagesThrow) {
  std::string encoded = encode(RenderRequest{1, "{}", 0});
  for (std::size_t cut = 0; cut < encoded.size(); ++cut)
    EXPECT_THROW(decode_render_request(encoded.substr(0, cut)), Error) << "cut at " << cut;
  EXPECT_THROW(decode_render_request(encoded + "x"), Error);  // trailing bytes
  EXPECT_THROW(decode_render_response(encoded), Error);       // another type
  RenderResponse response;
  std::string bad_status = encode(response);
  bad_status[9] = 99;  // type (1) + id (8), then the status byte
  EXPECT_THROW(decode_render_response(bad_status), Error);
}

TEST(Protocol, FramesCrossASocketIntactAndLarge) {
  SocketPair pair;
  RenderResponse big;
  big.id = 99;
  big.image.resize(3 << 20);
  for (std::size_t i = 0; i < big.image.size(); ++i) big.image[i] = static_cast<std::uint8_t>(i * 31);
  std::string encoded = encode(big);
  std::thread writer([&] { EXPECT_TRUE(write_frame(pair.fds[0], encoded)); });
  std::optional<Frame> frame = read_frame(pair.fds[1]);
  writer.join();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->type, MessageType::render_response);
  EXPECT_EQ(decode_render_response(frame->payload).image, big.image);
}

TEST(Protocol, CleanEofIsNoFrameButAShortFrameThrows) {
  {
    SocketPair pair;
    pair.close_end(0);
    EXPECT_FALSE(read_frame(pair.fds[1]));
  }
  {
    SocketPair pair;
    std::string encoded = encode(RenderRequest{1, "{}", 0});
    const char header[4] = {static_cast<char>(encoded.size() + 10), 0, 0, 0};  // promises more than follows
    ASSERT_EQ(::write(pair.fds[0], header, 4), 4);
    ASSERT_EQ(::write(pair.fds[0], encoded.data(), encoded.size()), static_cast<ssize_t>(encoded.size()));
    pair.close_end(0);
    EXPECT_THROW(read_frame(pair.fds[1]), Error);
  }
  {
    SocketPair pair;
    const char huge[4] = {0, 0, 0, 0x7f};  // ~2 GiB: over kMaxFrameBytes
    ASSERT_EQ(::write(pair.fds[0], huge, 4), 4);
    EXPECT_THROW(read_frame(pair.fds[1]), Error);
  }
}

TEST(Protocol, WriteToAClosedPeerReportsFalseWithoutSigpipe) {
  SocketPair pair;
  pair.close_end(1);
  EXPECT_FALSE(write_frame(pair.fds[0], encode(RenderRequest{1, "{}", 0})));
}

}  // namespace
}  // namespace glint::protocol
