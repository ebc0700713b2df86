// parse_scene: every field, default and shorthand of docs/SCENE.md.
// Rejections are in parse_errors_test.cpp.
#include <gtest/gtest.h>

#include "api_test_helpers.h"

namespace glint {
namespace {

using test::parse_ok;

TEST(Parse, EmptyDocumentIsTheDefaultScene) {
  const Scene scene = parse_ok("{}");
  EXPECT_EQ(scene, Scene{});
  EXPECT_EQ(scene.width, 512);
  EXPECT_EQ(scene.height, 512);
  EXPECT_EQ(scene.samples, 1);
  EXPECT_EQ(scene.format, ImageFormat::png);
  EXPECT_EQ(scene.shade_model, ShadeModel::smooth);
  EXPECT_EQ(scene.background, Color(0, 0, 0, 1));
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0], default_light(0));
  EXPECT_TRUE(scene.lights[0].enabled);
  EXPECT_TRUE(scene.objects.empty());
}

TEST(Parse, LightsAbsentEmptyAndIndexed) {
  EXPECT_TRUE(parse_ok(R"({"lights": []})").lights.empty());
  const Scene scene = parse_ok(R"({"lights": [{}, {}, {"diffuse": 0.5}]})");
  ASSERT_EQ(scene.lights.size(), 3u);
  EXPECT_EQ(scene.lights[0].diffuse, Color(1, 1, 1, 1));  // entry i has light i's defaults
  EXPECT_EQ(scene.lights[1].diffuse, Color(0, 0, 0, 1));
  EXPECT_EQ(scene.lights[1].specular, Color(0, 0, 0, 1));
  EXPECT_EQ(scene.lights[2].diffuse, Color(0.5, 0.5, 0.5, 1));
  EXPECT_EQ(parse_ok(R"({"lights": [{},{},{},{},{},{},{},{}]})").lights.size(), 8u);
}

TEST(Parse, TopLevelFields) {
  const Scene scene = parse_ok(R"({"width": 64, "height": 32, "background": [0.1, 0.2, 0.3],
      "samples": 4, "format": "png16", "shadeModel": "flat"})");
  EXPECT_EQ(scene.width, 64);
  EXPECT_EQ(scene.height, 32);
  EXPECT_EQ(scene.background, Color(0.1, 0.2, 0.3, 1));
  EXPECT_EQ(scene.samples, 4);
  EXPECT_EQ(scene.format, ImageFormat::png16);
  EXPECT_EQ(scene.shade_model, ShadeModel::flat);
  EXPECT_EQ(parse_ok(R"({"format": "exr", "shadeModel": "phong"})").format, ImageFormat::exr);
  EXPECT_EQ(parse_ok(R"({"shadeModel": "phong"})").shade_model, ShadeModel::phong);
  EXPECT_EQ(parse_ok(R"({"width": 64.0})").width, 64);  // an integral number is an integer
}

TEST(Parse, ColorForms) {
  EXPECT_EQ(parse_ok(R"({"background": 0.25})").background, Color(0.25, 0.25, 0.25, 1));
  EXPECT_EQ(parse_ok(R"({"background": [1, 0, 0]})").background, Color(1, 0, 0, 1));
  EXPECT_EQ(parse_ok(R"({"background": [1, 0, 0, 0.5]})").background, Color(1, 0, 0, 0.5));
  // Light colours may exceed 1 or be negative (GL does not clamp them on input).
  EXPECT_EQ(parse_ok(R"({"lights": [{"diffuse": [2, -1, 0]}]})").lights[0].diffuse,
            Color(2, -1, 0, 1));
}

TEST(Parse, Camera) {
  const Camera camera = parse_ok(R"({"camera": {"eye": [1, 2, 3], "center": [0, 1, 0],
      "up": [0, 0, 1], "fovy": 30, "near": 0.5, "far": 50}})")
                            .camera;
  EXPECT_EQ(camera.eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(camera.center, glm::dvec3(0, 1, 0));
  EXPECT_EQ(camera.up, glm::dvec3(0, 0, 1));
  EXPECT_EQ(camera.fovy_deg, 30);
  EXPECT_EQ(camera.near_plane, 0.5);
  EXPECT_EQ(camera.far_plane, 50);
  EXPECT_EQ(camera.projection, Projection::perspective);
  const Camera ortho = parse_ok(R"({"camera": {"projection": "ortho", "left": -2, "right": 3,
      "bottom": -4, "top": 5, "near": -1, "far": 1}})")
                           .camera;
  EXPECT_EQ(ortho.projection, Projection::ortho);
  EXPECT_EQ(ortho.left, -2);
  EXPECT_EQ(ortho.right, 3);
  EXPECT_EQ(ortho.bottom, -4);
  EXPECT_EQ(ortho.top, 5);
  EXPECT_EQ(ortho.near_plane, -1);  // a negative near is legal for glOrtho
  EXPECT_EQ(parse_ok("{}").camera, Camera{});
}

TEST(Parse, LightModel) {
  const LightModel model = parse_ok(R"({"lightModel": {"ambient": [0.1, 0.2, 0.3, 0.4],
      "localViewer": true, "twoSide": true, "colorControl": "separateSpecular",
      "specularTerm": "reflection"}})")
                               .light_model;
  EXPECT_EQ(model.ambient, Color(0.1, 0.2, 0.3, 0.4));
  EXPECT_TRUE(model.local_viewer);
  EXPECT_TRUE(model.two_side);
  EXPECT_EQ(model.color_control, ColorControl::separate_specular);
  EXPECT_EQ(model.specular_term, SpecularTerm::reflection);
  EXPECT_EQ(parse_ok("{}").light_model.ambient, Color(0.2, 0.2, 0.2, 1));
}

TEST(Parse, EveryLightField) {
  const Light light = parse_ok(R"({"lights": [{"enabled": false, "position": [1, 2, 3, 1],
      "space": "eye", "ambient": 0.1, "diffuse": [0.2, 0.3, 0.4], "specular": [0.5, 0.6, 0.7, 0.8],
      "constantAttenuation": 0.5, "linearAttenuation": 0.25, "quadraticAttenuation": 0.125,
      "spotDirection": [0, -1, 0], "spotCutoff": 45, "spotExponent": 12}]})")
                          .lights[0];
  EXPECT_FALSE(light.enabled);
  EXPECT_EQ(light.position, glm::dvec4(1, 2, 3, 1));
  EXPECT_EQ(light.space, LightSpace::eye);
  EXPECT_EQ(light.ambient, Color(0.1, 0.1, 0.1, 1));
  EXPECT_EQ(light.diffuse, Color(0.2, 0.3, 0.4, 1));
  EXPECT_EQ(light.specular, Color(0.5, 0.6, 0.7, 0.8));
  EXPECT_EQ(light.constant_attenuation, 0.5);
  EXPECT_EQ(light.linear_attenuation, 0.25);
  EXPECT_EQ(light.quadratic_attenuation, 0.125);
  EXPECT_EQ(light.spot_direction, glm::dvec3(0, -1, 0));
  EXPECT_EQ(light.spot_cutoff_deg, 45);
  EXPECT_EQ(light.spot_exponent, 12);
  EXPECT_EQ(parse_ok(R"({"lights": [{"spotCutoff": 180}, {"spotCutoff": 0},
      {"spotCutoff": 90}]})")
                .lights[2]
                .spot_cutoff_deg,
            90);
}

TEST(Parse, LightColorShorthandSetsAllThree) {
  const Light light = parse_ok(R"({"lights": [{}, {"color": [1, 0.5, 0]}]})").lights[1];
  EXPECT_EQ(light.ambient, Color(1, 0.5, 0, 1));
  EXPECT_EQ(light.diffuse, Color(1, 0.5, 0, 1));
  EXPECT_EQ(light.specular, Color(1, 0.5, 0, 1));
}

TEST(Parse, ExplicitLightColorWinsOverShorthandInAnyOrder) {
  for (const char* text : {R"({"lights": [{"color": [1, 0, 0], "specular": 1}]})",
                           R"({"lights": [{"specular": 1, "color": [1, 0, 0]}]})"}) {
    const Light light = parse_ok(text).lights[0];
    EXPECT_EQ(light.specular, Color(1, 1, 1, 1)) << text;
    EXPECT_EQ(light.diffuse, Color(1, 0, 0, 1)) << text;
    EXPECT_EQ(light.ambient, Color(1, 0, 0, 1)) << text;
  }
}

TEST(Parse, MaterialFieldsAndColorShorthand) {
  const Material m = parse_ok(R"({"objects": [{"shape": "cube", "material": {"ambient": 0.1,
      "diffuse": [0.2, 0.3, 0.4, 0.5], "specular": 1, "emission": [0, 0.1, 0], "shininess": 64}}]})")
                         .objects[0]
                         .material;
  EXPECT_EQ(m.ambient, Color(0.1, 0.1, 0.1, 1));
  EXPECT_EQ(m.diffuse, Color(0.2, 0.3, 0.4, 0.5));
  EXPECT_EQ(m.specular, Color(1, 1, 1, 1));
  EXPECT_EQ(m.emission, Color(0, 0.1, 0, 1));
  EXPECT_EQ(m.shininess, 64);
  const Material shorthand = parse_ok(R"({"objects": [{"shape": "cube",
      "material": {"color": [1, 0, 0]}}]})")
                                 .objects[0]
                                 .material;
  EXPECT_EQ(shorthand.ambient, Color(1, 0, 0, 1));
  EXPECT_EQ(shorthand.diffuse, Color(1, 0, 0, 1));
  EXPECT_EQ(shorthand.specular, Color(0, 0, 0, 1));  // color leaves specular alone
  const Material explicit_wins = parse_ok(R"({"objects": [{"shape": "cube",
      "material": {"diffuse": 0.5, "color": [1, 0, 0]}}]})")
                                     .objects[0]
                                     .material;
  EXPECT_EQ(explicit_wins.diffuse, Color(0.5, 0.5, 0.5, 1));
  EXPECT_EQ(explicit_wins.ambient, Color(1, 0, 0, 1));
}

TEST(Parse, MaterialsByNameAndBackMaterial) {
  const Scene scene = parse_ok(R"({
      "objects": [{"shape": "cube", "material": "red"},
                  {"shape": "cube", "material": "red", "backMaterial": "blue"},
                  {"shape": "cube", "material": {"diffuse": 1}},
                  {"shape": "cube", "backMaterial": {"diffuse": 0.5}},
                  {"shape": "cube"}],
      "materials": {"red": {"color": [1, 0, 0]}, "blue": {"diffuse": [0, 0, 1]}}})");
  EXPECT_EQ(scene.objects[0].material.diffuse, Color(1, 0, 0, 1));
  EXPECT_EQ(scene.objects[0].back_material, scene.objects[0].material);  // defaults to material
  EXPECT_EQ(scene.objects[1].back_material.diffuse, Color(0, 0, 1, 1));
  EXPECT_EQ(scene.objects[2].back_material.diffuse, Color(1, 1, 1, 1));
  EXPECT_EQ(scene.objects[3].material, Material{});
  EXPECT_EQ(scene.objects[3].back_material.diffuse, Color(0.5, 0.5, 0.5, 1));
  EXPECT_EQ(scene.objects[4].material, Material{});
  EXPECT_EQ(scene.objects[4].back_material, Material{});
}

TEST(Parse, ObjectShadeModelDefaultsToTheScenes) {
  const Scene scene = parse_ok(R"({"objects": [{"shape": "cube"},
      {"shape": "cube", "shadeModel": "smooth"}], "shadeModel": "flat"})");
  EXPECT_EQ(scene.objects[0].shade_model, ShadeModel::flat);
  EXPECT_EQ(scene.objects[1].shade_model, ShadeModel::smooth);
  EXPECT_EQ(parse_ok(R"({"objects": [{"shape": "cube"}]})").objects[0].shade_model,
            ShadeModel::smooth);
}

struct KindDefaults {
  const char* name;
  ShapeKind kind;
};

TEST(Parse, EveryShapeKindWithItsDefaults) {
  for (const KindDefaults& k : {KindDefaults{"sphere", ShapeKind::sphere},
                                {"cube", ShapeKind::cube},
                                {"cone", ShapeKind::cone},
                                {"cylinder", ShapeKind::cylinder},
                                {"torus", ShapeKind::torus},
                                {"disk", ShapeKind::disk},
                                {"square", ShapeKind::square},
                                {"teapot", ShapeKind::teapot},
                                {"tetrahedron", ShapeKind::tetrahedron},
                                {"octahedron", ShapeKind::octahedron},
                                {"dodecahedron", ShapeKind::dodecahedron},
                                {"icosahedron", ShapeKind::icosahedron}}) {
    const Shape shape =
        parse_ok(std::string(R"({"objects": [{"shape": ")") + k.name + R"("}]})").objects[0].shape;
    EXPECT_EQ(shape, default_shape(k.kind)) << k.name;
  }
  const Shape cone = parse_ok(R"({"objects": [{"shape": "cone"}]})").objects[0].shape;
  EXPECT_EQ(cone.base, 1);
  EXPECT_EQ(cone.height, 1);
  EXPECT_EQ(cone.slices, 32);
  EXPECT_EQ(cone.stacks, 8);
}

TEST(Parse, ShapeParameters) {
  const Scene scene = parse_ok(R"({"objects": [
      {"shape": "sphere", "radius": 2, "slices": 10, "stacks": 5},
      {"shape": "cone", "base": 0.5, "height": 2, "slices": 5, "stacks": 2},
      {"shape": "cylinder", "radius": 0.3, "height": 1.5, "slices": 7, "stacks": 3},
      {"shape": "torus", "innerRadius": 0.1, "outerRadius": 0.9, "sides": 5, "rings": 6},
      {"shape": "disk", "innerRadius": 0.2, "outerRadius": 0.8, "slices": 9, "loops": 2},
      {"shape": "square", "subdivisions": [3, 2]},
      {"shape": "teapot", "size": 0.7}, {"shape": "cube", "size": 3}]})");
  const auto& o = scene.objects;
  EXPECT_EQ(o[0].shape.radius, 2);
  EXPECT_EQ(o[0].shape.slices, 10);
  EXPECT_EQ(o[0].shape.stacks, 5);
  EXPECT_EQ(o[1].shape.base, 0.5);
  EXPECT_EQ(o[1].shape.height, 2);
  EXPECT_EQ(o[1].shape.stacks, 2);
  EXPECT_EQ(o[2].shape.radius, 0.3);
  EXPECT_EQ(o[2].shape.stacks, 3);
  EXPECT_EQ(o[3].shape.inner_radius, 0.1);
  EXPECT_EQ(o[3].shape.outer_radius, 0.9);
  EXPECT_EQ(o[3].shape.sides, 5);
  EXPECT_EQ(o[3].shape.rings, 6);
  EXPECT_EQ(o[4].shape.inner_radius, 0.2);
  EXPECT_EQ(o[4].shape.loops, 2);
  EXPECT_EQ(o[5].shape.subdivisions, (std::array<int, 2>{3, 2}));
  EXPECT_EQ(o[6].shape.size, 0.7);
  EXPECT_EQ(o[7].shape.size, 3);
}

TEST(Parse, Meshes) {
  const Scene scene = parse_ok(R"({"objects": [
      {"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0]},
      {"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0],
       "normals": [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1], "indices": [0, 1, 2, 2, 1, 3]}]})");
  EXPECT_EQ(scene.objects[0].shape.kind, ShapeKind::mesh);
  EXPECT_EQ(scene.objects[0].shape.positions.size(), 9u);
  EXPECT_TRUE(scene.objects[0].shape.normals.empty());
  EXPECT_TRUE(scene.objects[0].shape.indices.empty());
  EXPECT_EQ(scene.objects[1].shape.normals.size(), 12u);
  EXPECT_EQ(scene.objects[1].shape.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
}

TEST(Parse, TransformStepsKeptInOrder) {
  const auto steps = parse_ok(R"({"objects": [{"shape": "cube", "transform": [
      {"translate": [1, 2, 3]}, {"rotate": [45, 0, 0, 2]}, {"scale": 2}, {"scale": [1, -1, 0.5]},
      {"matrix": [1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 4, 5, 6, 1]}]}]})")
                         .objects[0]
                         .transform;
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_EQ(steps[0].kind, TransformStep::Kind::translate);
  EXPECT_EQ(steps[0].values[2], 3);
  EXPECT_EQ(steps[1].kind, TransformStep::Kind::rotate);
  EXPECT_EQ(steps[1].values[0], 45);
  EXPECT_EQ(steps[1].values[3], 2);  // the model keeps the axis as given
  EXPECT_EQ(steps[2].kind, TransformStep::Kind::scale);
  EXPECT_EQ(steps[2].values[0], 2);
  EXPECT_EQ(steps[2].values[1], 2);
  EXPECT_EQ(steps[2].values[2], 2);
  EXPECT_EQ(steps[3].values[1], -1);  // a mirror is invertible
  EXPECT_EQ(steps[4].kind, TransformStep::Kind::matrix);
  EXPECT_EQ(steps[4].values[12], 4);
}

TEST(Parse, OrderedAndSortedJsonGiveTheSameScene) {
  for (const std::string& text : test::example_scenes())
    EXPECT_EQ(parse_scene(nlohmann::json::parse(text)).scene,
              parse_scene(nlohmann::ordered_json::parse(text)).scene)
        << text;
}

TEST(Parse, EveryExampleAndGoldenSceneParses) {
  for (const std::string& text : test::example_scenes()) EXPECT_NO_THROW(parse_ok(text)) << text;
  for (const auto& path : test::golden_scene_files())
    EXPECT_NO_THROW(parse_ok(test::read_text(path))) << path;
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

TEST(ParseExtensions, PngCompressionDefaultsToTheServersLevel) {
  Limits limits;
  limits.default_png_compression = 7;
  EXPECT_EQ(test::parse("{}", limits).scene->png_compression, 7);
  EXPECT_EQ(test::parse(R"({"pngCompression": 0})", limits).scene->png_compression, 0);
  const ParseResult bad = test::parse(R"({"pngCompression": 10})");
  ASSERT_EQ(bad.problems.size(), 1u);
  EXPECT_EQ(bad.problems[0].pointer, "/pngCompression");
  EXPECT_EQ(bad.problems[0].code, "out_of_range");
}

TEST(ParseExtensions, RendererChoosesGlOrReference) {
  EXPECT_EQ(test::parse_ok("{}").renderer, RendererKind::gl);
  EXPECT_EQ(test::parse_ok(R"({"renderer": "reference"})").renderer, RendererKind::reference);
  const ParseResult bad = test::parse(R"({"renderer": "raytracer"})");
  ASSERT_EQ(bad.problems.size(), 1u);
  EXPECT_EQ(bad.problems[0].pointer, "/renderer");
  EXPECT_EQ(bad.problems[0].code, "invalid_value");
}

}  // namespace
}  // namespace glint
