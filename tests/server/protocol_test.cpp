#include "server/protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <thread>

#include "api/presets.h"
#include "renderer/error.h"
#include "api/schema.h"
#include "tests/api/adversarial_bodies.h"
#include "tests/api/api_test_helpers.h"
#include "tests/api/mutations.h"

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
  RenderRequest request{7, std::string("scene\0tail", 10), 1700000000123};
  RenderRequest request_back = decode_render_request(encode(request));
  EXPECT_EQ(request_back.id, 7u);
  EXPECT_EQ(request_back.scene, request.scene);  // embedded NUL survives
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
  std::string encoded = encode(RenderRequest{1, encode_scene(Scene{}), 0});
  for (std::size_t cut = 0; cut < encoded.size(); ++cut)
    EXPECT_THROW(decode_render_request(encoded.substr(0, cut)), Error) << "cut at " << cut;
  EXPECT_THROW(decode_render_request(encoded + "x"), Error);  // trailing bytes
  EXPECT_THROW(decode_render_response(encoded), Error);       // another type
  RenderResponse response;
  std::string bad_status = encode(response);
  bad_status[9] = 99;  // type (1) + id (8), then the status byte
  EXPECT_THROW(decode_render_response(bad_status), Error);
}

// Every scene the api tests know (every field and shorthand between them),
// every preset and golden case, and one with what parsing alone cannot
// give (a model's triangle count): the worker's Scene is the HTTP process's.
std::vector<Scene> scenes_to_round_trip() {
  std::vector<Scene> scenes;
  for (const std::string& text : test::example_scenes()) scenes.push_back(test::parse_ok(text));
  for (const PresetInfo& preset : list_presets())
    if (ParseResult parsed = parse_scene(*preset_scene(preset.name)); parsed.scene) scenes.push_back(*parsed.scene);
  for (const auto& file : test::golden_scene_files()) scenes.push_back(test::parse_ok(test::read_text(file)));
  Scene model = test::parse_ok(R"({"terms": ["diffuse", "light:0"], "objects": [{"shape": "mesh",
      "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0], "normals": [0, 0, 1, 0, 0, 1, 0, 0, 1], "indices": [0, 1, 2]}]})");
  model.objects.push_back(model.objects.front());
  model.objects.back().shape = default_shape(ShapeKind::model);
  model.objects.back().shape.model = "sha256:" + std::string(64, 'a');
  model.objects.back().shape.fit = false;
  model.objects.back().shape.model_triangles = 1234567;
  scenes.push_back(model);
  return scenes;
}

TEST(Protocol, EveryKnownSceneRoundTripsExactly) {
  const std::vector<Scene> scenes = scenes_to_round_trip();
  ASSERT_GT(scenes.size(), 30u);
  for (std::size_t i = 0; i < scenes.size(); ++i)
    EXPECT_EQ(decode_scene(encode_scene(scenes[i])), scenes[i]) << "scene " << i;
}

// Scenes nobody wrote by hand: every mutated document (tests/api/mutations.h)
// the validator accepts crosses to the worker unchanged.
TEST(Protocol, EveryAcceptedMutatedSceneRoundTrips) {
  const std::vector<nlohmann::json> bases = test::mutation_bases();
  int accepted = 0;
  for (std::uint32_t seed = 1; seed <= 2000; ++seed) {
    test::Mutator mutator(seed);
    const ParseResult parsed = parse_scene(mutator.mutate(bases[seed % bases.size()], mutator.integer(1, 4)));
    if (!parsed.ok()) continue;
    ++accepted;
    ASSERT_EQ(decode_scene(encode_scene(*parsed.scene)), *parsed.scene) << "seed " << seed;
  }
  EXPECT_GT(accepted, 200);
}

TEST(Protocol, EveryEnumValueCrossesAndOnePastTheLastThrows) {
  Scene scene = test::parse_ok(R"({"objects": [{"shape": "sphere", "transform": [{"rotate": [30, 0, 1, 0]}]}]})");
  scene.format = ImageFormat::exr;  // the last of each
  scene.renderer = RendererKind::reference;
  scene.detail = Detail::automatic;
  scene.shade_model = ShadeModel::phong;
  scene.camera.projection = Projection::ortho;
  scene.light_model.color_control = ColorControl::separate_specular;
  scene.light_model.specular_term = SpecularTerm::reflection;
  scene.lights.front().space = LightSpace::eye;
  Object& object = scene.objects.front();
  object.shape.kind = ShapeKind::model;
  object.transform.front().kind = TransformStep::Kind::matrix;
  object.shade_model = ShadeModel::phong;
  object.detail = ObjectDetail::automatic;
  object.front_face = FrontFace::cw;
  EXPECT_EQ(decode_scene(encode_scene(scene)), scene);
  Scene past = scene;
  past.objects.front().front_face = static_cast<FrontFace>(2);
  EXPECT_THROW(decode_scene(encode_scene(past)), Error);
  past = scene;
  past.objects.front().transform.front().kind = static_cast<TransformStep::Kind>(4);
  EXPECT_THROW(decode_scene(encode_scene(past)), Error);
}

TEST(Protocol, ATruncatedOrCorruptSceneThrowsAndAllocatesNothingItClaims) {
  Scene scene = test::parse_ok(R"({"terms": ["ambient"], "objects": [{"shape": "cube"}]})");
  const std::string encoded = encode_scene(scene);
  for (std::size_t cut = 0; cut < encoded.size(); ++cut)
    EXPECT_THROW(decode_scene(encoded.substr(0, cut)), Error) << "cut at " << cut;
  EXPECT_THROW(decode_scene(encoded + "x"), Error);  // trailing bytes
  // The last field is the terms: u32 count, then each as u32 length and
  // bytes. A count of 4 billion is refused before anything is allocated.
  std::string corrupt = encoded;
  const std::size_t terms_count = corrupt.size() - (4 + 4 + 7);
  for (int i = 0; i < 4; ++i) corrupt[terms_count + static_cast<std::size_t>(i)] = '\xff';
  EXPECT_THROW(decode_scene(corrupt), Error);
}

// The worker frame of a scene is bounded as its canonical text is
// (tests/api/parse_cost_test.cpp): at most 25 bytes per body byte plus 4 KiB,
// for every hostile body that validates, each shape's smallest object
// repeated (both materials in every object), a mesh of short numbers (8
// bytes each) and a long transform (only the numbers each step has).
TEST(Protocol, TheSceneFrameIsBoundedByTheBody) {
  constexpr std::size_t kExpansion = 25, kConstant = 4096;
  std::vector<std::string> bodies;
  for (const adversarial::Body& body : adversarial::bodies())
    for (const std::size_t size : {std::size_t{4} << 10, std::size_t{256} << 10}) bodies.push_back(body.make(size));
  for (const std::string_view kind : enum_names<ShapeKind>()) {
    if (kind == "mesh" || kind == "model") continue;  // need positions, a stored model
    const std::string object = R"({"shape":")" + std::string(kind) + R"("})";
    bodies.push_back(adversarial::repeated("{\"objects\":[", [&](std::size_t) { return object; }, "]}", 16 << 10));
  }
  bodies.push_back(adversarial::wide_mesh(64 << 10));
  for (const char* step : {R"({"scale":1})", R"({"rotate":[1,0,0,1]})", R"({"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]})"})
    bodies.push_back(adversarial::repeated(R"({"objects":[{"shape":"cube","transform":[)",
                                           [&](std::size_t) { return std::string(step); }, "]}]}", 64 << 10));
  std::size_t valid = 0;
  for (const std::string& body : bodies) {
    const ParseResult parsed = parse_scene_text(body);
    if (!parsed.ok()) continue;
    ++valid;
    EXPECT_LE(encode_scene(*parsed.scene).size(), kExpansion * body.size() + kConstant) << body.substr(0, 80);
  }
  EXPECT_GE(valid, 17u);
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
    std::string encoded = encode(RenderRequest{1, encode_scene(Scene{}), 0});
    const std::size_t promised = encoded.size() + 10;  // more than follows
    const char header[4] = {static_cast<char>(promised & 0xff), static_cast<char>(promised >> 8), 0, 0};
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
  EXPECT_FALSE(write_frame(pair.fds[0], encode(RenderRequest{1, encode_scene(Scene{}), 0})));
}

}  // namespace
}  // namespace glint::protocol
