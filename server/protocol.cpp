#include "server/protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "api/schema.h"
#include "renderer/error.h"
#include "server/iovec_advance.h"

namespace glint::protocol {
namespace {

// Each message's fields are listed once, in visit(), and read or written by
// the same list, so the two directions cannot disagree.
class Writer {
 public:
  explicit Writer(MessageType type) { little_endian(static_cast<std::uint8_t>(type), 1); }
  void field(bool value) { little_endian(value ? 1 : 0, 1); }
  void field(int value) { little_endian(static_cast<std::uint32_t>(value), 4); }
  void field(std::int64_t value) { little_endian(static_cast<std::uint64_t>(value), 8); }
  void field(std::uint64_t value) { little_endian(value, 8); }
  void field(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    little_endian(bits, 8);
  }
  void field(const std::string& value) { bytes(value); }
  void field(const std::vector<std::uint8_t>& value) {
    bytes(std::string_view(reinterpret_cast<const char*>(value.data()), value.size()));
  }
  template <class E>
  requires std::is_enum_v<E> void field(E value) { little_endian(static_cast<std::uint64_t>(value), 1); }
  template <int N>
  void field(const glm::vec<N, double>& value) {
    for (int i = 0; i < N; ++i) field(value[i]);
  }
  template <class T, std::size_t N>
  void field(const std::array<T, N>& value) {
    for (const T& each : value) field(each);
  }
  // Numbers in bulk (a mesh's arrays): their bytes as they are, on a little-endian host.
  template <class T>
  requires std::is_arithmetic_v<T> void field(const std::vector<T>& value) {
    count(value.size());
    if constexpr (std::endian::native == std::endian::little) {
      if (!value.empty()) out_.append(reinterpret_cast<const char*>(value.data()), value.size() * sizeof(T));
    } else {
      for (T each : value) field(each);
    }
  }
  void field(std::uint32_t value) { little_endian(value, 4); }
  void field(const std::vector<std::string>& value) {
    count(value.size());
    for (const std::string& each : value) field(each);
  }
  template <class T, class Each>
  void sequence(const std::vector<T>& items, Each each) {
    count(items.size());
    for (const T& item : items) each(item);
  }
  template <std::size_t N>
  void first(const std::array<double, N>& values, std::size_t count) {  // the rest are zero
    for (std::size_t i = 0; i < count; ++i) field(values[i]);
  }
  std::string take() { return std::move(out_); }

 private:
  void bytes(std::string_view value) {
    count(value.size());
    out_.append(value);
  }
  void count(std::size_t size) {
    if (size > kMaxFrameBytes) throw Error("protocol: field too large");
    little_endian(size, 4);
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
  void field(int& value) { value = static_cast<int>(static_cast<std::uint32_t>(little_endian(4))); }
  void field(std::int64_t& value) { value = static_cast<std::int64_t>(little_endian(8)); }
  void field(std::uint64_t& value) { value = little_endian(8); }
  void field(double& value) {
    std::uint64_t bits = little_endian(8);
    std::memcpy(&value, &bits, sizeof value);
  }
  void field(std::string& value) { value = std::string(bytes()); }
  void field(std::vector<std::uint8_t>& value) {  // one memcpy (assign() from char copies byte by byte)
    std::string_view data = bytes();
    value.resize(data.size());
    if (!data.empty()) std::memcpy(value.data(), data.data(), data.size());
  }
  // Every enum of the scene has its JSON names (api/schema.h), and so its count.
  template <class E>
  requires std::is_enum_v<E> void field(E& value) {
    const std::uint64_t raw = little_endian(1);
    if (raw >= enum_count<E>()) throw Error("protocol: enum value out of range");
    value = static_cast<E>(raw);
  }
  template <int N>
  void field(glm::vec<N, double>& value) {
    for (int i = 0; i < N; ++i) field(value[i]);
  }
  template <class T, std::size_t N>
  void field(std::array<T, N>& value) {
    for (T& each : value) field(each);
  }
  template <class T>
  requires std::is_arithmetic_v<T> void field(std::vector<T>& value) {
    const std::size_t size = count(sizeof(T));
    value.resize(size);
    if constexpr (std::endian::native == std::endian::little) {
      const std::string_view bytes = take(size * sizeof(T));
      if (size > 0) std::memcpy(value.data(), bytes.data(), bytes.size());  // an empty vector's data() may be null
    } else {
      for (T& each : value) field(each);
    }
  }
  void field(std::uint32_t& value) { value = static_cast<std::uint32_t>(little_endian(4)); }
  void field(std::vector<std::string>& value) {
    value.resize(count(4));
    for (std::string& each : value) field(each);
  }
  template <class T, class Each>
  void sequence(std::vector<T>& items, Each each) {
    items.assign(count(1), T{});
    for (T& item : items) each(item);
  }
  template <std::size_t N>
  void first(std::array<double, N>& values, std::size_t count) {
    values = {};
    for (std::size_t i = 0; i < count; ++i) field(values[i]);
  }
  std::uint8_t type() { return static_cast<std::uint8_t>(little_endian(1)); }
  void finish() const {
    if (!in_.empty()) throw Error("protocol: " + std::to_string(in_.size()) + " trailing bytes");
  }

 private:
  std::string_view bytes() { return take(static_cast<std::size_t>(little_endian(4))); }
  // A count of items of at least `item_bytes` each: never more than the
  // bytes left could hold, so a corrupt count allocates nothing.
  std::size_t count(std::size_t item_bytes) {
    const auto size = static_cast<std::size_t>(little_endian(4));
    if (size > in_.size() / item_bytes) throw Error("protocol: truncated message");
    return size;
  }
  template <class E>
  static std::size_t enum_count() {
    if constexpr (std::is_same_v<E, RenderStatus>) return static_cast<std::size_t>(RenderStatus::too_late) + 1;
    else if constexpr (std::is_same_v<E, TransformStep::Kind>) return transform_step_specs().size();
    else return enum_names<E>().size();
  }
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

// The scene, every member of every struct (api/scene.h), in declaration
// order. The sizes below are a tripwire: a member added to the model
// changes its struct's size and stops the build here until it is added.
#if defined(__x86_64__) || defined(__aarch64__)
static_assert(sizeof(Camera) == 136 && sizeof(LightModel) == 48 && sizeof(Light) == 208 &&
                  sizeof(Material) == 136 && sizeof(TransformStep) == 136 && sizeof(Shape) == 208 &&
                  sizeof(Object) == 520 && sizeof(Scene) == 344,
              "a member was added to the scene model: add it to visit_scene() and its parts");
#endif

template <class Io, class C>
void visit_camera(Io& io, C& c) {
  io.field(c.eye), io.field(c.center), io.field(c.up), io.field(c.projection), io.field(c.fovy_deg);
  io.field(c.left), io.field(c.right), io.field(c.bottom), io.field(c.top);
  io.field(c.near_plane), io.field(c.far_plane);
}

template <class Io, class M>
void visit_light_model(Io& io, M& m) {
  io.field(m.ambient), io.field(m.local_viewer), io.field(m.two_side), io.field(m.color_control);
  io.field(m.specular_term);
}

template <class Io, class L>
void visit_light(Io& io, L& l) {
  io.field(l.enabled), io.field(l.position), io.field(l.space), io.field(l.ambient), io.field(l.diffuse);
  io.field(l.specular), io.field(l.constant_attenuation), io.field(l.linear_attenuation);
  io.field(l.quadratic_attenuation), io.field(l.spot_direction), io.field(l.spot_cutoff_deg);
  io.field(l.spot_exponent);
}

template <class Io, class M>
void visit_material(Io& io, M& m) {
  io.field(m.ambient), io.field(m.diffuse), io.field(m.specular), io.field(m.emission), io.field(m.shininess);
}

template <class Io, class S>
void visit_shape(Io& io, S& s) {
  io.field(s.kind), io.field(s.radius), io.field(s.size), io.field(s.base), io.field(s.height);
  io.field(s.inner_radius), io.field(s.outer_radius), io.field(s.slices), io.field(s.stacks);
  io.field(s.sides), io.field(s.rings), io.field(s.loops), io.field(s.subdivisions);
  io.field(s.positions), io.field(s.normals), io.field(s.indices);
  io.field(s.model), io.field(s.fit), io.field(s.model_triangles);
}

std::size_t step_length(TransformStep::Kind kind) {
  const auto index = static_cast<std::size_t>(kind);
  if (index >= transform_step_specs().size()) throw Error("protocol: unknown transform step");
  return static_cast<std::size_t>(transform_step_specs()[index].length);
}

template <class Io, class O>
void visit_object(Io& io, O& o) {
  visit_shape(io, o.shape);
  io.sequence(o.transform, [&](auto& step) {  // only the numbers its kind has (glRotate's 4, ...)
    io.field(step.kind);
    io.first(step.values, step_length(step.kind));
  });
  visit_material(io, o.material);
  visit_material(io, o.back_material);
  io.field(o.shade_model), io.field(o.detail), io.field(o.front_face);
}

template <class Io, class S>
void visit_scene(Io& io, S& s) {
  io.field(s.width), io.field(s.height), io.field(s.background), io.field(s.samples), io.field(s.format);
  io.field(s.png_compression), io.field(s.renderer), io.field(s.detail), io.field(s.max_pixel_error);
  io.field(s.max_shading_error), io.field(s.shade_model), io.field(s.lighting);
  visit_camera(io, s.camera);
  visit_light_model(io, s.light_model);
  io.sequence(s.lights, [&](auto& light) { visit_light(io, light); });
  io.sequence(s.objects, [&](auto& object) { visit_object(io, object); });
  io.field(s.terms);
}

template <class Io, class Message>
void visit_render_request(Io& io, Message& m) {
  io.field(m.id);
  io.field(m.scene);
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

// Writes the parts in order, in one sendmsg() when the socket takes them
// all (a frame's header and payload: the reader wakes once, not for the
// header alone).
bool write_all(int fd, std::array<iovec, 2> parts) {
  msghdr message{};
  message.msg_iov = parts.data();
  message.msg_iovlen = parts.size();
  while (message.msg_iovlen > 0) {
    ssize_t n = ::sendmsg(fd, &message, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    advance_past_sent(message, static_cast<std::size_t>(n));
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
std::string encode_scene(const Scene& scene) {
  Writer out(MessageType::scene);
  visit_scene(out, scene);
  return out.take();
}
Scene decode_scene(std::string_view encoded) {
  return read_message<Scene>(encoded, MessageType::scene, [](auto& io, auto& m) { visit_scene(io, m); });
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
  return write_all(fd, {iovec{header, sizeof header}, iovec{const_cast<char*>(encoded.data()), encoded.size()}});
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
