// renderer/model_import.h on real files (assimp-testmodels) and on crafted ones.
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/model_import.h"
#include "tests/renderer/model_test_files.h"

namespace glint {
namespace {

using test::model_file;

ModelImport import_of(const std::string& relative) {
  return import_model(model_file(relative), std::nullopt, ModelImportLimits{});
}

TEST(ModelImport, WusonInEveryFormatHasTheSameTriangles) {
  GLINT_SKIP_WITHOUT_ASSIMP_MODELS();
  // The same mesh exported from one Blender file as OBJ, PLY, STL and OFF:
  // 3732 triangles each, once every format's polygons are triangulated.
  for (const char* file : {"OBJ/WusonOBJ.obj", "PLY/Wuson.ply", "STL/Wuson.stl", "OFF/Wuson.off"}) {
    SCOPED_TRACE(file);
    const ModelImport imported = import_of(file);
    ASSERT_TRUE(imported.mesh) << imported.code << ": " << imported.message;
    EXPECT_EQ(imported.mesh->triangle_count(), 3732);
    EXPECT_EQ(imported.mesh->normals.size(), imported.mesh->positions.size());
  }
}

TEST(ModelImport, SniffsEachFormatFromItsBytes) {
  GLINT_SKIP_WITHOUT_ASSIMP_MODELS();
  const std::pair<const char*, ModelFormat> cases[] = {
      {"OBJ/WusonOBJ.obj", ModelFormat::obj},      {"PLY/Wuson.ply", ModelFormat::ply},
      {"PLY/cube_binary.ply", ModelFormat::ply},   {"STL/Wuson.stl", ModelFormat::stl},
      {"STL/Spider_ascii.stl", ModelFormat::stl},  {"STL/Spider_binary.stl", ModelFormat::stl},
      {"OFF/Wuson.off", ModelFormat::off},
      {"glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf", ModelFormat::gltf},
      {"glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", ModelFormat::glb}};
  for (const auto& [file, format] : cases) {
    SCOPED_TRACE(file);
    EXPECT_EQ(sniff_format(model_file(file)), format);
  }
}

TEST(ModelImport, StlJoinsVerticesByPositionSoSpiderMatchesItsObj) {
  GLINT_SKIP_WITHOUT_ASSIMP_MODELS();
  const ModelImport obj = import_of("OBJ/spider.obj");
  const ModelImport ascii = import_of("STL/Spider_ascii.stl");
  const ModelImport binary = import_of("STL/Spider_binary.stl");
  ASSERT_TRUE(obj.mesh && ascii.mesh && binary.mesh);
  EXPECT_EQ(ascii.mesh->triangle_count(), binary.mesh->triangle_count());
  EXPECT_EQ(ascii.mesh->vertex_count(), binary.mesh->vertex_count());
  // Facet normals dropped: a vertex is shared by its triangles, as in the OBJ,
  // rather than repeated once per facet (three per triangle).
  EXPECT_LT(binary.mesh->vertex_count(), binary.mesh->triangle_count());
}

TEST(ModelImport, GltfEmbeddedAndBinaryGiveOneMergedModel) {
  GLINT_SKIP_WITHOUT_ASSIMP_MODELS();
  const ModelImport embedded = import_of("glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf");
  const ModelImport binary = import_of("glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
  ASSERT_TRUE(embedded.mesh) << embedded.message;
  ASSERT_TRUE(binary.mesh) << binary.message;
  EXPECT_EQ(embedded.mesh->triangle_count(), 12);  // a box
  EXPECT_EQ(embedded.mesh->positions, binary.mesh->positions);
}

TEST(ModelImport, NodeTransformsAreApplied) {
  // A node that translates its mesh by (10, 0, 0): the imported positions are moved.
  const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "translation": [10, 0, 0]}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]})";
  const ModelImport imported = import_model(gltf, std::nullopt, {});
  ASSERT_TRUE(imported.mesh) << imported.code << ": " << imported.message;
  glm::dvec3 low, high;
  mesh_bounds(*imported.mesh, low, high);
  EXPECT_EQ(low, glm::dvec3(10, 0, 0));
  EXPECT_EQ(high, glm::dvec3(11, 1, 0));
  // No normals in the file: the contract's area-weighted ones, +z for this CCW triangle.
  EXPECT_FLOAT_EQ(imported.mesh->normals[2], 1.0f);
}

TEST(ModelImport, LimitsAreProblemsNamingTheCounts) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
  ModelImport imported = import_model(obj, ModelFormat::obj, ModelImportLimits{.max_vertices = 3});
  EXPECT_EQ(imported.code, "too_many_vertices");
  EXPECT_NE(imported.message.find("got 4"), std::string::npos) << imported.message;
  imported = import_model(obj, ModelFormat::obj, ModelImportLimits{.max_triangles = 1});
  EXPECT_EQ(imported.code, "too_many_triangles");
  imported = import_model(obj, std::nullopt, {});
  ASSERT_TRUE(imported.mesh);
  EXPECT_EQ(imported.mesh->triangle_count(), 2);
  EXPECT_EQ(imported.mesh->vertex_count(), 4);  // joined, none repeated
}

TEST(ModelImport, BadBytesAreProblemsNotCrashes) {
  EXPECT_EQ(import_model("hello", std::nullopt, {}).code, "unsupported_format");
  EXPECT_EQ(import_model("solid x\nfacet normal 0 0 1\n", ModelFormat::stl, {}).code, "invalid_model");
  // Only a line: nothing to light (Assimp drops the line, then has no mesh at all).
  const ModelImport line = import_model("v 0 0 0\nv 1 0 0\nl 1 2\n", ModelFormat::obj, {});
  EXPECT_FALSE(line.mesh);
  EXPECT_TRUE(line.code == "no_triangles" || line.code == "invalid_model") << line.code;
  EXPECT_FALSE(line.message.empty());
  EXPECT_FALSE(import_model(std::string("glTF\x02\0\0\0\xff\xff\xff\xff", 12), std::nullopt, {}).mesh);
}

TEST(ModelImport, ReadsNoOtherFile) {
  // A glTF whose buffer is a local file: the importer sees only the bytes
  // given, so the file is not found and nothing of it enters a model.
  const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"byteLength": 36, "uri": "/etc/hostname"}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]})";
  EXPECT_FALSE(import_model(gltf, ModelFormat::gltf, {}).mesh);
}

TEST(ModelImport, FormatNamesAndMediaTypes) {
  EXPECT_EQ(format_from_name("model/gltf-binary"), ModelFormat::glb);
  EXPECT_EQ(format_from_name("model/gltf+json; charset=utf-8"), ModelFormat::gltf);
  EXPECT_EQ(format_from_name(".STL"), ModelFormat::stl);
  EXPECT_EQ(format_from_name("model/obj"), ModelFormat::obj);
  EXPECT_EQ(format_from_name("application/octet-stream"), std::nullopt);
  EXPECT_EQ(format_from_name("fbx"), std::nullopt);
}

}  // namespace
}  // namespace glint
