// The HTTP process and its render workers talk over a Unix socketpair in
// length-prefixed frames:
//
//   u32 length (little-endian, of what follows) | u8 type | payload
//
// Payload fields are little-endian integers, IEEE doubles, and
// length-prefixed byte strings (u32 length, bytes). One request frame gets
// exactly one response frame, with the request's id. A worker may be sent a
// second request before it has answered the first (WorkerPoolOptions::
// pipeline): it renders the second while it encodes the first, and answers
// in the order it was asked.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/limits.h"
#include "api/scene.h"
#include "renderer/renderer.h"

namespace glint::protocol {

enum class MessageType : std::uint8_t {
  hello = 1, render_request = 2, render_response = 3, import_request = 4,
  scene = 5  // not a frame of its own: the scene inside a RenderRequest
};

// Sent once by a worker when its Renderer is up (or has failed to come up).
struct Hello {
  std::int64_t pid = 0;
  bool ok = false;
  std::string error;  // why the Renderer could not be made, when !ok
  GlInfo gl;
  Limits gl_limits;
};

struct RenderRequest {
  std::uint64_t id = 0;
  // encode_scene() of a validated scene (pngCompression resolved): the
  // worker reads the HTTP process's Scene as it is, with no JSON to parse.
  std::string scene;
  std::int64_t deadline_unix_ms = 0;  // the worker skips work already too late
};

// A model file to import (renderer/model_import.h) and store in the
// worker's --model-dir; answered by a RenderResponse whose `image` is a JSON
// object: {"model": <info>} or {"problem": {"code", "message"}}.
struct ImportRequest {
  std::uint64_t id = 0;
  std::string format;      // "obj", ...; empty: sniffed from the bytes
  std::string file_bytes;
  std::int64_t max_vertices = 0, max_triangles = 0;
  std::int64_t deadline_unix_ms = 0;
};

enum class RenderStatus : std::uint8_t { ok = 0, invalid_scene = 1, render_failed = 2, too_late = 3 };

struct RenderResponse {
  std::uint64_t id = 0;
  RenderStatus status = RenderStatus::ok;
  std::string error;
  std::int64_t triangles = 0;
  double render_ms = 0, readback_ms = 0, encode_ms = 0;
  std::vector<std::uint8_t> image;  // encoded (PNG or EXR)
};

struct Frame {
  MessageType type;
  std::string payload;
};

// The clock of deadline_unix_ms: shared by processes, unlike the steady one.
inline std::int64_t unix_ms_now() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// 1 GiB: a 4096x4096 float RGBA image is 256 MiB before compression.
inline constexpr std::uint32_t kMaxFrameBytes = 1u << 30;

std::string encode(const Hello& message);
std::string encode(const RenderRequest& message);
std::string encode(const RenderResponse& message);
std::string encode(const ImportRequest& message);
// The scene model in binary: decode_scene(encode_scene(s)) == s, for every
// member (a tripwire in protocol.cpp stops the build when one is added).
std::string encode_scene(const Scene& scene);
Scene decode_scene(std::string_view encoded);
// Each throws glint::Error on a truncated or malformed payload.
Hello decode_hello(std::string_view payload);
RenderRequest decode_render_request(std::string_view payload);
RenderResponse decode_render_response(std::string_view payload);
ImportRequest decode_import_request(std::string_view payload);

// Blocking frame I/O on a stream socket. write_frame sends the header and
// payload (`encoded` is what encode() returned: type byte + fields) and
// returns false if the peer is gone; it throws glint::Error, sending
// nothing, for a frame over `max_bytes`. read_frame returns nullopt on a
// clean EOF before a frame starts and throws glint::Error on a short or
// oversized frame or a read error.
bool write_frame(int fd, std::string_view encoded, std::uint32_t max_bytes = kMaxFrameBytes);
std::optional<Frame> read_frame(int fd, std::uint32_t max_bytes = kMaxFrameBytes);

}  // namespace glint::protocol
