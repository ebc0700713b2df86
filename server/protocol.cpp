#include "server/protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "renderer/error.h"

namespace glint::protocol {
namespace {

// Each message's fields are listed once, in visit(), and read or written by
// the same list, so the two directions cannot disagree.
class Writer {
 public:
  explicit Writer(MessageType type) { little_endian(static_cast<std::uint8_t>(type), 1); }
  void field(bool value) { little_endian(value ? 1 : 0, 1); }
  void field(int value) { little_endian(static_cast<std::uint64_t>(std::int64_t{value}), 8); }
  void field(std::int64_t value) { little_endian(static_cast<std::uint64_t>(value), 8); }
  void field(std::uint64_t value) { little_endian(value, 8); }
  void field(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    little_endian(bits, 8);
  }
  void field(RenderStatus value) { little_endian(static_cast<std::uint8_t>(value), 1); }
  void field(const std::string& value) { bytes(value); }
  void field(const std::vector<std::uint8_t>& value) {
    bytes(std::string_view(reinterpret_cast<const char*>(value.data()), value.size()));
  }
  std::string take() { return std::move(out_); }

 private:
  void bytes(std::string_view value) {
    if (value.size() > kMaxFrameBytes) throw Error("protocol: field too large");
    little_endian(value.size(), 4);
    out_.append(value);
  }
  void little_endian(std::uint64_t value, int count) {
    for (int i = 0; i < count; ++i) out_.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
  }
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  void field(bool& value) { value = little_endian(1) != 0; }
  void field(int& value) {
    auto wide = static_cast<std::int64_t>(little_endian(8));
    if (wide < INT32_MIN || wide > INT32_MAX) throw Error("protocol: integer out of range");
    value = static_cast<int>(wide);
  }
  void field(std::int64_t& value) { value = static_cast<std::int64_t>(little_endian(8)); }
  void field(std::uint64_t& value) { value = little_endian(8); }
  void field(double& value) {
    std::uint64_t bits = little_endian(8);
    std::memcpy(&value, &bits, sizeof value);
  }
  void field(RenderStatus& value) {
    std::uint64_t raw = little_endian(1);
    if (raw > static_cast<std::uint8_t>(RenderStatus::too_late)) throw Error("protocol: unknown render status");
    value = static_cast<RenderStatus>(raw);
  }
  void field(std::string& value) { value = std::string(bytes()); }
  void field(std::vector<std::uint8_t>& value) {
    std::string_view data = bytes();
    value.assign(data.begin(), data.end());
  }
  std::uint8_t type() { return static_cast<std::uint8_t>(little_endian(1)); }
  void finish() const {
    if (!in_.empty()) throw Error("protocol: " + std::to_string(in_.size()) + " trailing bytes");
  }

 private:
  std::string_view bytes() { return take(static_cast<std::size_t>(little_endian(4))); }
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

// Hello may be const (writing) or not (reading); likewise below.
template <class Io, class Message>
void visit_hello(Io& io, Message& m) {
  io.field(m.pid);
  io.field(m.ok);
  io.field(m.error);
  for (auto* text : {&m.gl.egl_platform, &m.gl.egl_vendor, &m.gl.egl_version, &m.gl.gl_vendor, &m.gl.gl_renderer,
                     &m.gl.gl_version, &m.gl.glsl_version})
    io.field(*text);
  io.field(m.gl.max_samples);
  io.field(m.gl.max_renderbuffer_size);
  io.field(m.gl.max_viewport_dims[0]);
  io.field(m.gl.max_viewport_dims[1]);
  io.field(m.gl_limits.max_width);
  io.field(m.gl_limits.max_height);
  io.field(m.gl_limits.max_pixels);
  io.field(m.gl_limits.max_samples);
  io.field(m.gl_limits.max_triangles);
}

template <class Io, class Message>
void visit_render_request(Io& io, Message& m) {
  io.field(m.id);
  io.field(m.scene_text);
  io.field(m.deadline_unix_ms);
}

template <class Io, class Message>
void visit_import_request(Io& io, Message& m) {
  io.field(m.id);
  io.field(m.format);
  io.field(m.file_bytes);
  io.field(m.max_vertices);
  io.field(m.max_triangles);
  io.field(m.deadline_unix_ms);
}

template <class Io, class Message>
void visit_render_response(Io& io, Message& m) {
  io.field(m.id);
  io.field(m.status);
  io.field(m.error);
  io.field(m.triangles);
  io.field(m.render_ms);
  io.field(m.readback_ms);
  io.field(m.encode_ms);
  io.field(m.image);
}

template <class Message, class Visit>
std::string write_message(MessageType type, const Message& message, Visit visit) {
  Writer out(type);
  visit(out, message);
  return out.take();
}

template <class Message, class Visit>
Message read_message(std::string_view payload, MessageType type, Visit visit) {
  Reader in(payload);
  if (in.type() != static_cast<std::uint8_t>(type)) throw Error("protocol: unexpected message type");
  Message message;
  visit(in, message);
  in.finish();
  return message;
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
  return write_message(MessageType::hello, message, [](auto& io, auto& m) { visit_hello(io, m); });
}
std::string encode(const RenderRequest& message) {
  return write_message(MessageType::render_request, message, [](auto& io, auto& m) { visit_render_request(io, m); });
}
std::string encode(const RenderResponse& message) {
  return write_message(MessageType::render_response, message,
                       [](auto& io, auto& m) { visit_render_response(io, m); });
}
std::string encode(const ImportRequest& message) {
  return write_message(MessageType::import_request, message, [](auto& io, auto& m) { visit_import_request(io, m); });
}
ImportRequest decode_import_request(std::string_view payload) {
  return read_message<ImportRequest>(payload, MessageType::import_request,
                                     [](auto& io, auto& m) { visit_import_request(io, m); });
}
Hello decode_hello(std::string_view payload) {
  return read_message<Hello>(payload, MessageType::hello, [](auto& io, auto& m) { visit_hello(io, m); });
}
RenderRequest decode_render_request(std::string_view payload) {
  return read_message<RenderRequest>(payload, MessageType::render_request,
                                     [](auto& io, auto& m) { visit_render_request(io, m); });
}
RenderResponse decode_render_response(std::string_view payload) {
  return read_message<RenderResponse>(payload, MessageType::render_response,
                                      [](auto& io, auto& m) { visit_render_response(io, m); });
}

bool write_frame(int fd, std::string_view encoded, std::uint32_t max_bytes) {
  if (encoded.size() > max_bytes)
    throw Error("protocol: a frame of " + std::to_string(encoded.size()) + " bytes is over the limit of " +
                std::to_string(max_bytes));
  char header[4];
  auto size = static_cast<std::uint32_t>(encoded.size());
  for (int i = 0; i < 4; ++i) header[i] = static_cast<char>((size >> (8 * i)) & 0xff);
  return write_all(fd, header, sizeof header) && write_all(fd, encoded.data(), encoded.size());
}

std::optional<Frame> read_frame(int fd, std::uint32_t max_bytes) {
  char header[4];
  std::size_t got = read_all(fd, header, sizeof header);
  if (got == 0) return std::nullopt;
  if (got < sizeof header) throw Error("protocol: truncated frame header");
  std::uint32_t size = 0;
  for (int i = 0; i < 4; ++i) size |= std::uint32_t{static_cast<std::uint8_t>(header[i])} << (8 * i);
  if (size == 0 || size > max_bytes) throw Error("protocol: bad frame length " + std::to_string(size));
  std::string payload(size, '\0');
  if (read_all(fd, payload.data(), size) < size) throw Error("protocol: truncated frame");
  Frame frame{static_cast<MessageType>(static_cast<std::uint8_t>(payload[0])), std::move(payload)};
  return frame;
}

}  // namespace glint::protocol
