// tessellate() against the real libraries: Debian 12's freeglut 3.4.0
// (libglut.so.3.12) and GLU 9.0.2 (libGLU.so.1) draw into a
// compatibility-profile context in GL_FEEDBACK mode, and the triangles GL
// hands back -- after Mesa has split the strips, fans and quad strips -- must
// be ours, in the same order, with the same vertex order (winding and
// provoking vertex), bit for bit.
//
// Capture: feedback reports window coordinates, which lose bits in the
// viewport transform, so the data comes through texture unit 0 instead, in
// two passes over the same draw: GL_OBJECT_LINEAR texgen with the identity
// planes gives the object-space position exactly (x*1 + y*0 + z*0 + w*0),
// GL_NORMAL_MAP texgen the normal (the modelview is the identity). The
// projection only shrinks the shape into the clip volume so nothing is
// clipped (clipping would interpolate).
//
// freeglut's solids refuse to draw before glutInit, which needs an X display
// (there is none here). They need nothing else from it (with no current
// window they take the GL 1.1 client-array path), so the test sets the one
// flag glutInit would set, fgState.Initialised: byte 28 of the exported
// fgState (freeglut 3.4.0 src/fg_internal.h, SFG_State: two SFG_XYUse of 12
// bytes, an unsigned DisplayMode, then the GLboolean; glutSolidSphere tests
// `cmpb $0x0,0x1c(fgState)` in the Debian binary).
//
// Triangles with two identical vertices (position and normal) cover no
// pixels; GL may drop them (freeglut's pole strips make many) and so may we
// (the teapot's collapsed lid row is kept by us), so both sides are compared
// without them.
#if GLINT_HAVE_GLUT_GLU

#define GL_GLEXT_PROTOTYPES 1
#include <GL/freeglut.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

#include "renderer/egl_context.h"
#include "renderer/shapes.h"

extern "C" unsigned char fgState[];  // freeglut's SFG_State, as bytes

namespace glint {
namespace {

struct Vertex {
  std::array<float, 3> position, normal;
  bool operator==(const Vertex& other) const {
    return position == other.position && normal == other.normal;  // float ==: -0 == +0
  }
};
using Triangle = std::array<Vertex, 3>;

bool has_area(const Triangle& t) { return !(t[0] == t[1] || t[1] == t[2] || t[0] == t[2]); }

class ShapeReferenceTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = std::make_unique<EglContext>(EglPlatform::surfaceless, GlProfile::compatibility);
    fgState[28] = 1;  // fgState.Initialised = GL_TRUE (see the top of this file)
  }
  static void TearDownTestSuite() { context_.reset(); }

  void SetUp() override {
    context_->make_current();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glScalef(1.0f / 16, 1.0f / 16, 1.0f / 16);  // everything well inside the clip volume
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    // A surfaceless context has no default framebuffer: draws need an FBO,
    // feedback or not.
    glGenRenderbuffers(1, &renderbuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 64, 64);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer_);
    ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER),
              static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    glViewport(0, 0, 64, 64);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    // Texgen only reaches the feedback with texturing on: a complete 1x1 texture.
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    const unsigned char white[4] = {255, 255, 255, 255};
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glEnable(GL_TEXTURE_2D);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
  void TearDown() override {
    glDeleteTextures(1, &texture_);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &renderbuffer_);
  }

  // One feedback pass: the texture coordinates (s, t, r) of every triangle vertex.
  static std::vector<std::array<std::array<float, 3>, 3>> feedback(
      const std::function<void()>& draw) {
    std::vector<GLfloat> buffer(1 << 22);
    glFeedbackBuffer(static_cast<GLsizei>(buffer.size()), GL_4D_COLOR_TEXTURE, buffer.data());
    glRenderMode(GL_FEEDBACK);
    draw();
    const GLint used = glRenderMode(GL_RENDER);
    EXPECT_GE(used, 0) << "feedback buffer overflow";
    std::vector<std::array<std::array<float, 3>, 3>> triangles;
    constexpr int kVertexFloats = 4 + 4 + 4;  // window xyzw, colour, texture strq
    for (GLint i = 0; i < used;) {
      const GLint token = static_cast<GLint>(buffer[i++]);
      EXPECT_EQ(token, GL_POLYGON_TOKEN);
      const GLint count = static_cast<GLint>(buffer[i++]);
      EXPECT_EQ(count, 3);
      std::array<std::array<float, 3>, 3> triangle{};
      for (GLint v = 0; v < count; ++v, i += kVertexFloats) {
        for (int k = 0; k < 3; ++k) triangle[v][k] = buffer[i + 8 + k];
      }
      triangles.push_back(triangle);
    }
    return triangles;
  }

  // Both passes, joined, with `z_offset` added to the positions (GLU disks
  // drawn at z = 0 under a glTranslate, as glint folds the translation in).
  static std::vector<Triangle> capture(const std::function<void()>& draw, float z_offset = 0) {
    const GLfloat planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    const GLenum enables[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                               GL_TEXTURE_GEN_Q};
    for (int c = 0; c < 4; ++c) {
      glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
      glTexGenfv(coords[c], GL_OBJECT_PLANE, planes[c]);
      glEnable(enables[c]);
    }
    const auto positions = feedback(draw);
    for (int c = 0; c < 3; ++c) glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glDisable(GL_TEXTURE_GEN_Q);
    const auto normals = feedback(draw);
    for (GLenum e : enables) glDisable(e);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    std::vector<Triangle> triangles;
    EXPECT_EQ(positions.size(), normals.size());
    for (std::size_t t = 0; t < std::min(positions.size(), normals.size()); ++t) {
      Triangle triangle;
      for (int v = 0; v < 3; ++v) {
        triangle[v].position = positions[t][v];
        triangle[v].position[2] += z_offset;
        triangle[v].normal = normals[t][v];
      }
      if (has_area(triangle)) triangles.push_back(triangle);
    }
    return triangles;
  }

  static std::vector<Triangle> ours(const Shape& shape) {
    const MeshData mesh = tessellate(shape);
    std::vector<Triangle> triangles;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      Triangle triangle;
      for (int v = 0; v < 3; ++v) {
        const std::size_t i = mesh.indices[t + v] * 3;
        triangle[v].position = {mesh.positions[i], mesh.positions[i + 1], mesh.positions[i + 2]};
        triangle[v].normal = {mesh.normals[i], mesh.normals[i + 1], mesh.normals[i + 2]};
      }
      if (has_area(triangle)) triangles.push_back(triangle);
    }
    return triangles;
  }

  static void expect_same(const std::vector<Triangle>& reference, const Shape& shape) {
    const std::vector<Triangle> mine = ours(shape);
    ASSERT_GT(reference.size(), 0u);
    ASSERT_EQ(mine.size(), reference.size());
    int mismatches = 0;
    for (std::size_t t = 0; t < mine.size() && mismatches < 5; ++t) {
      for (int v = 0; v < 3; ++v) {
        if (mine[t][v] == reference[t][v]) continue;
        ++mismatches;
        const Vertex &a = mine[t][v], &b = reference[t][v];
        ADD_FAILURE() << "triangle " << t << " vertex " << v << ": ours (" << a.position[0] << ", "
                      << a.position[1] << ", " << a.position[2] << ") n (" << a.normal[0] << ", "
                      << a.normal[1] << ", " << a.normal[2] << "), GL's (" << b.position[0] << ", "
                      << b.position[1] << ", " << b.position[2] << ") n (" << b.normal[0] << ", "
                      << b.normal[1] << ", " << b.normal[2] << ")";
        break;
      }
    }
  }

  static inline std::unique_ptr<EglContext> context_;
  GLuint texture_ = 0, framebuffer_ = 0, renderbuffer_ = 0;
};

Shape make(ShapeKind kind) { return default_shape(kind); }

TEST_F(ShapeReferenceTest, GlutSolidSphere) {
  for (auto [radius, slices, stacks] :
       {std::tuple{1.0, 32, 16}, {0.7, 5, 3}, {2.5, 17, 9}, {1.0, 3, 2}}) {
    Shape s = make(ShapeKind::sphere);
    s.radius = radius, s.slices = slices, s.stacks = stacks;
    SCOPED_TRACE(testing::Message() << "sphere " << radius << " " << slices << " " << stacks);
    expect_same(capture([&] { glutSolidSphere(radius, slices, stacks); }), s);
  }
}

TEST_F(ShapeReferenceTest, GlutSolidCone) {
  for (auto [base, height, slices, stacks] :
       {std::tuple{1.0, 1.0, 32, 8}, {0.3, 2.5, 7, 13}, {1.7, 0.4, 3, 1}}) {
    Shape s = make(ShapeKind::cone);
    s.base = base, s.height = height, s.slices = slices, s.stacks = stacks;
    SCOPED_TRACE(testing::Message()
                 << "cone " << base << " " << height << " " << slices << " " << stacks);
    expect_same(capture([&] { glutSolidCone(base, height, slices, stacks); }), s);
  }
}

TEST_F(ShapeReferenceTest, GlutSolidTorus) {
  for (auto [inner, outer, sides, rings] :
       {std::tuple{0.25, 1.0, 16, 32}, {0.5, 1.3, 5, 7}, {0.1, 2.0, 3, 3}}) {
    Shape s = make(ShapeKind::torus);
    s.inner_radius = inner, s.outer_radius = outer, s.sides = sides, s.rings = rings;
    SCOPED_TRACE(testing::Message()
                 << "torus " << inner << " " << outer << " " << sides << " " << rings);
    expect_same(capture([&] { glutSolidTorus(inner, outer, sides, rings); }), s);
  }
}

TEST_F(ShapeReferenceTest, GlutSolidCubeAndTeapot) {
  for (double size : {1.0, 2.5, 0.3}) {
    SCOPED_TRACE(testing::Message() << "size " << size);
    Shape cube = make(ShapeKind::cube);
    cube.size = size;
    expect_same(capture([&] { glutSolidCube(size); }), cube);
  }
  // freeglut caches the teapot's normals from its first call, so only the
  // first size is comparable for normals: one size per process, size 1.
  expect_same(capture([] { glutSolidTeapot(1.0); }), make(ShapeKind::teapot));
}

TEST_F(ShapeReferenceTest, GlutPlatonicSolids) {
  expect_same(capture([] { glutSolidTetrahedron(); }), make(ShapeKind::tetrahedron));
  expect_same(capture([] { glutSolidOctahedron(); }), make(ShapeKind::octahedron));
  expect_same(capture([] { glutSolidDodecahedron(); }), make(ShapeKind::dodecahedron));
  expect_same(capture([] { glutSolidIcosahedron(); }), make(ShapeKind::icosahedron));
}

TEST_F(ShapeReferenceTest, GluCylinderWithDiskCaps) {
  for (auto [radius, height, slices, stacks] :
       {std::tuple{1.0, 1.0, 32, 1}, {0.4, 3.0, 7, 5}, {1.3, 0.7, 300, 2}}) {
    Shape s = make(ShapeKind::cylinder);
    s.radius = radius, s.height = height, s.slices = slices, s.stacks = stacks;
    SCOPED_TRACE(testing::Message()
                 << "cylinder " << radius << " " << height << " " << slices << " " << stacks);
    GLUquadric* quadric = gluNewQuadric();
    std::vector<Triangle> reference = capture([&] {
      gluQuadricOrientation(quadric, GLU_OUTSIDE);
      gluCylinder(quadric, radius, radius, height, slices, stacks);
      gluQuadricOrientation(quadric, GLU_INSIDE);
      gluDisk(quadric, 0, radius, slices, 1);
    });
    const std::vector<Triangle> top = capture(
        [&] {
          gluQuadricOrientation(quadric, GLU_OUTSIDE);
          gluDisk(quadric, 0, radius, slices, 1);
        },
        static_cast<float>(height));
    gluDeleteQuadric(quadric);
    reference.insert(reference.end(), top.begin(), top.end());
    expect_same(reference, s);
  }
}

TEST_F(ShapeReferenceTest, GluDisk) {
  for (auto [inner, outer, slices, loops] :
       {std::tuple{0.0, 1.0, 32, 1}, {0.0, 2.0, 9, 4}, {0.3, 1.2, 5, 3}, {0.5, 0.5, 3, 2}}) {
    Shape s = make(ShapeKind::disk);
    s.inner_radius = inner, s.outer_radius = outer, s.slices = slices, s.loops = loops;
    SCOPED_TRACE(testing::Message()
                 << "disk " << inner << " " << outer << " " << slices << " " << loops);
    GLUquadric* quadric = gluNewQuadric();
    const std::vector<Triangle> reference =
        capture([&] { gluDisk(quadric, inner, outer, slices, loops); });
    gluDeleteQuadric(quadric);
    if (inner == outer) {  // zero-width rings: nothing with area on either side
      EXPECT_TRUE(reference.empty());
      EXPECT_TRUE(ours(s).empty());
    } else {
      expect_same(reference, s);
    }
  }
}

}  // namespace
}  // namespace glint

#else  // no freeglut or GLU at configure time: said, not passed off as passing

#include <gtest/gtest.h>

TEST(ShapesReference, NeedsFreeglutAndGlu) {
  GTEST_SKIP() << "freeglut or GLU was not found when configuring (apt-get install freeglut3-dev "
                  "libglu1-mesa-dev): tessellate() is not checked against them";
}

#endif  // GLINT_HAVE_GLUT_GLU
