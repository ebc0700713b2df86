#include "server/protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "renderer/error.h"

namespace glint::protocol {
namespace {

class Writer {
 public:
  explicit Writer(MessageType type) { u8(static_cast<std::uint8_t>(type)); }
  void u8(std::uint8_t value) { out_.push_back(static_cast<char>(value)); }
  void u32(std::uint32_t value) { little_endian(value, 4); }
  void i64(std::int64_t value) { little_endian(static_cast<std::uint64_t>(value), 8); }
  void u64(std::uint64_t value) { little_endian(value, 8); }
  void f64(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    u64(bits);
  }
  void bytes(std::string_view value) {
    u32(static_cast<std::uint32_t>(value.size()));
    out_.append(value);
  }
  std::string take() { return std::move(out_); }

 private:
  void little_endian(std::uint64_t value, int count) {
    for (int i = 0; i < count; ++i) out_.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
  }
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(take(1)[0]); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(little_endian(4)); }
  std::int64_t i64() { return static_cast<std::int64_t>(little_endian(8)); }
  std::uint64_t u64() { return little_endian(8); }
  double f64() {
    std::uint64_t bits = u64();
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  std::string_view bytes() { return take(u32()); }
  std::string string() { return std::string(bytes()); }
  void finish() const {
    if (!in_.empty()) throw Error("protocol: " + std::to_string(in_.size()) + " trailing bytes");
  }

 private:
  std::string_view take(std::size_t count) {
    if (count > in_.size()) throw Error("protocol: truncated message");
    std::string_view part = in_.substr(0, count);
    in_.remove_prefix(count);
    return part;
  }
  std::uint64_t little_endian(int count) {
    std::string_view part = take(static_cast<std::size_t>(count));
    std::uint64_t value = 0;
    for (int i = 0; i < count; ++i) value |= std::uint64_t{static_cast<std::uint8_t>(part[i])} << (8 * i);
    return value;
  }
  std::string_view in_;
};

Reader open(std::string_view payload, MessageType expected) {
  Reader reader(payload);
  if (reader.u8() != static_cast<std::uint8_t>(expected)) throw Error("protocol: unexpected message type");
  return reader;
}

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// Reads exactly `size` bytes; returns how many arrived before EOF.
std::size_t read_all(int fd, char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    ssize_t n = ::read(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(std::string("protocol: read: ") + std::strerror(errno));
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  return done;
}

}  // namespace

std::string encode(const Hello& message) {
  Writer out(MessageType::hello);
  out.i64(message.pid);
  out.u8(message.ok ? 1 : 0);
  out.bytes(message.error);
  const GlInfo& gl = message.gl;
  for (const std::string* text : {&gl.egl_platform, &gl.egl_vendor, &gl.egl_version, &gl.gl_vendor,
                                  &gl.gl_renderer, &gl.gl_version, &gl.glsl_version})
    out.bytes(*text);
  out.i64(gl.max_samples);
  out.i64(gl.max_renderbuffer_size);
  out.i64(gl.max_viewport_dims[0]);
  out.i64(gl.max_viewport_dims[1]);
  const Limits& limits = message.gl_limits;
  out.i64(limits.max_width);
  out.i64(limits.max_height);
  out.i64(limits.max_pixels);
  out.i64(limits.max_samples);
  out.i64(limits.max_triangles);
  return out.take();
}

Hello decode_hello(std::string_view payload) {
  Reader in = open(payload, MessageType::hello);
  Hello message;
  message.pid = in.i64();
  message.ok = in.u8() != 0;
  message.error = in.string();
  GlInfo& gl = message.gl;
  for (std::string* text : {&gl.egl_platform, &gl.egl_vendor, &gl.egl_version, &gl.gl_vendor,
                            &gl.gl_renderer, &gl.gl_version, &gl.glsl_version})
    *text = in.string();
  gl.max_samples = static_cast<int>(in.i64());
  gl.max_renderbuffer_size = static_cast<int>(in.i64());
  gl.max_viewport_dims[0] = static_cast<int>(in.i64());
  gl.max_viewport_dims[1] = static_cast<int>(in.i64());
  Limits& limits = message.gl_limits;
  limits.max_width = static_cast<int>(in.i64());
  limits.max_height = static_cast<int>(in.i64());
  limits.max_pixels = in.i64();
  limits.max_samples = static_cast<int>(in.i64());
  limits.max_triangles = in.i64();
  in.finish();
  return message;
}

std::string encode(const RenderRequest& message) {
  Writer out(MessageType::render_request);
  out.u64(message.id);
  out.bytes(message.scene_text);
  out.i64(message.png_compression);
  out.i64(message.deadline_unix_ms);
  return out.take();
}

RenderRequest decode_render_request(std::string_view payload) {
  Reader in = open(payload, MessageType::render_request);
  RenderRequest message;
  message.id = in.u64();
  message.scene_text = in.string();
  message.png_compression = static_cast<int>(in.i64());
  message.deadline_unix_ms = in.i64();
  in.finish();
  return message;
}

std::string encode(const RenderResponse& message) {
  Writer out(MessageType::render_response);
  out.u64(message.id);
  out.u8(static_cast<std::uint8_t>(message.status));
  out.bytes(message.error);
  out.i64(message.triangles);
  out.f64(message.render_ms);
  out.f64(message.readback_ms);
  out.f64(message.encode_ms);
  out.bytes(std::string_view(reinterpret_cast<const char*>(message.image.data()), message.image.size()));
  return out.take();
}

RenderResponse decode_render_response(std::string_view payload) {
  Reader in = open(payload, MessageType::render_response);
  RenderResponse message;
  message.id = in.u64();
  std::uint8_t status = in.u8();
  if (status > static_cast<std::uint8_t>(RenderStatus::too_late)) throw Error("protocol: unknown render status");
  message.status = static_cast<RenderStatus>(status);
  message.error = in.string();
  message.triangles = in.i64();
  message.render_ms = in.f64();
  message.readback_ms = in.f64();
  message.encode_ms = in.f64();
  std::string_view image = in.bytes();
  message.image.assign(image.begin(), image.end());
  in.finish();
  return message;
}

bool write_frame(int fd, std::string_view encoded) {
  if (encoded.size() > kMaxFrameBytes) throw Error("protocol: frame too large");
  char header[4];
  auto size = static_cast<std::uint32_t>(encoded.size());
  for (int i = 0; i < 4; ++i) header[i] = static_cast<char>((size >> (8 * i)) & 0xff);
  return write_all(fd, header, sizeof header) && write_all(fd, encoded.data(), encoded.size());
}

std::optional<Frame> read_frame(int fd) {
  char header[4];
  std::size_t got = read_all(fd, header, sizeof header);
  if (got == 0) return std::nullopt;
  if (got < sizeof header) throw Error("protocol: truncated frame header");
  std::uint32_t size = 0;
  for (int i = 0; i < 4; ++i) size |= std::uint32_t{static_cast<std::uint8_t>(header[i])} << (8 * i);
  if (size == 0 || size > kMaxFrameBytes) throw Error("protocol: bad frame length " + std::to_string(size));
  std::string payload(size, '\0');
  if (read_all(fd, payload.data(), size) < size) throw Error("protocol: truncated frame");
  Frame frame{static_cast<MessageType>(static_cast<std::uint8_t>(payload[0])), std::move(payload)};
  return frame;
}

}  // namespace glint::protocol
