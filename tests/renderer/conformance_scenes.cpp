// The hand-picked conformance scenes: one per feature of the lighting model
// (GL 2.1 §2.14.1, docs/LIGHTING.md), each in a flat and a smooth variant.
#include "tests/renderer/conformance_scenes.h"

#include <functional>
#include <utility>

#include "tests/renderer/scene_builders.h"

namespace glint::test {
namespace {

using namespace build;

using Builder = std::function<Scene(ShadeModel)>;

Scene jewel_and_ball(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lights = {directional({1, 1, 1}, gray(1), gray(1))};
  scene.objects = {object(jewel(8, 0.9, 1.1, 1.1), {translate(-1.1, 0, 0), rotate(70, 1, 0.3, 0)},
                          shiny(rgb(0.7, 0.1, 0.2), gray(1), 60), s),
                   object(sphere(32, 16, 0.9), {translate(1.1, 0, 0)},
                          shiny(rgb(0.1, 0.3, 0.8), gray(0.8), 30), s)};
  return scene;
}

Scene glut_solids(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lights = {directional({-1, 2, 3}, gray(0.9), gray(1)),
                  point({2, -1, 3}, rgb(0.3, 0.3, 0.5), rgb(0.5, 0.5, 1))};
  const Material gold =
      material(rgb(0.25, 0.2, 0.07), rgb(0.75, 0.6, 0.23), rgb(0.63, 0.56, 0.37), 51);
  scene.objects = {
      object(shape(ShapeKind::icosahedron), {translate(-1, 1, 0), scale(0.8)}, gold, s),
      object(shape(ShapeKind::octahedron), {translate(1, 1, 0), rotate(30, 1, 1, 0), scale(0.8)},
             gold, s),
      object(shape(ShapeKind::dodecahedron), {translate(-1, -1, 0), scale(0.45)}, gold, s),
      object(shape(ShapeKind::tetrahedron), {translate(1, -1, 0), rotate(40, 0, 1, 1), scale(0.8)},
             gold, s),
      object(shape(ShapeKind::cube), {rotate(45, 1, 1, 1), scale(0.5)}, gold, s)};
  return scene;
}

Scene material_study(ShadeModel s, std::vector<double> shininess, Color specular) {
  Scene scene = base_scene(s);
  scene.lights = {directional({1, 1, 2}, gray(1), gray(1)),
                  point({-3, 2, 3}, rgb(0.3, 0.2, 0.1), gray(0.6))};
  const double x0 = -1.5 * (static_cast<double>(shininess.size()) - 1) / 2;
  for (std::size_t i = 0; i < shininess.size(); ++i) {
    scene.objects.push_back(object(sphere(24, 12, 0.6),
                                   {translate(x0 + 1.5 * static_cast<double>(i), 0, 0)},
                                   shiny(rgb(0.5, 0.1, 0.1), specular, shininess[i]), s));
  }
  return scene;
}

Scene point_light(ShadeModel s, bool with_attenuation) {
  Scene scene = base_scene(s);
  Light light = point({1.2, 1.2, 1.5}, gray(1), gray(1), gray(0.1));
  if (with_attenuation) light = attenuated(light, 0.5, 0.3, 0.1);  // k0 < 1 brightens close by
  scene.lights = {light};
  scene.objects = {
      object(square(16, 16), centred_square(4, {translate(0, 0, -1)}),
             shiny(rgb(0.2, 0.6, 0.3), gray(0.5), 10), s),
      object(sphere(24, 12, 0.6), {translate(-0.8, -0.5, 0)},
             shiny(rgb(0.8, 0.6, 0.2), gray(1), 40), s),
      object(shape(ShapeKind::torus), {translate(0.9, -0.3, 0), rotate(60, 1, 0, 0), scale(0.6)},
             shiny(rgb(0.3, 0.3, 0.9), gray(0.7), 20), s)};
  return scene;
}

// The "shading large areas" lesson: a spotlight on a big square, coarse and fine.
Scene spot_square(ShadeModel s, int subdivisions, double cutoff_deg, double exponent,
                  double shininess = 20) {
  Scene scene = base_scene(s);
  scene.lights = {spot({0.3, 0.2, 2.5}, {-0.1, 0, -1}, cutoff_deg, exponent, gray(1))};
  scene.objects = {object(square(subdivisions, subdivisions), centred_square(4),
                          shiny(rgb(0.9, 0.9, 0.2), rgb(0.3, 0.2, 0.4), shininess), s)};
  return scene;
}

// Shininess 0 under attenuated point lights: the full specular colour
// wherever n.l > 0, attenuated. A square facing the viewer keeps n.h > 0,
// where Mesa's reference is exact (legacy_gl.cpp's workaround).
Scene attenuated_square(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lights = {
      attenuated(point({-1, 1, 1}, rgb(0.6, 0.5, 0.4), rgb(0.3, 0.3, 0.5)), 0.5, 0.4, 0.2),
      attenuated(point({1.5, -1, 0.5}, rgb(0.2, 0.3, 0.6), rgb(0.4, 0.1, 0.1)), 1, 0, 0.5)};
  scene.objects = {object(square(16, 16), centred_square(4),
                          material(gray(0.2), rgb(0.5, 0.5, 0.5), gray(1), 0), s)};
  return scene;
}

// A floor seen at a grazing angle, lit from the far side: the local viewer
// moves the highlight across it.
Scene viewer(ShadeModel s, bool local) {
  Scene scene = base_scene(s);
  scene.camera.eye = {0, 1.5, 4};
  scene.camera.center = {0, 0, 0};
  scene.light_model.local_viewer = local;
  scene.lights = {directional({0, 1, -1.5}, gray(0.5), gray(0.8)),
                  point({1.5, 1, 1}, rgb(0.3, 0.1, 0.1), rgb(1, 0.5, 0.5))};
  scene.objects = {object(square(32, 32), centred_square(6, {rotate(-90, 1, 0, 0)}),
                          shiny(rgb(0.2, 0.3, 0.4), gray(0.5), 60), s),
                   object(sphere(20, 10, 0.5), {translate(0, 0.5, 0)},
                          shiny(rgb(0.6, 0.6, 0.6), gray(1), 80), s)};
  return scene;
}

// One square showing its back (rotated 160 degrees about y), one its front:
// back faces take the back material and -n only with twoSide.
Scene two_sided_squares(ShadeModel s, bool two_side) {
  Scene scene = base_scene(s);
  scene.light_model.two_side = two_side;
  scene.lights = {directional({0.3, 0.4, 1}, gray(1), gray(1)),
                  point({0, 0, -3}, rgb(0.2, 0.2, 0.6), gray(0.5))};
  Object back =
      object(square(8, 8),
             {translate(-1, 0, 0), rotate(160, 0, 1, 0), scale(1.6), translate(-0.5, -0.5, 0)},
             shiny(rgb(0.8, 0.1, 0.1), gray(0.5), 10), s);
  back.back_material =
      material(rgb(0.1, 0.3, 0.1), rgb(0.1, 0.8, 0.2), rgb(0.9, 0.9, 0.2), 40, rgb(0, 0, 0.1));
  Object front = back;
  front.transform = {translate(1, 0, 0), rotate(-40, 0, 1, 0), scale(1.6),
                     translate(-0.5, -0.5, 0)};
  scene.objects = {back, front};
  return scene;
}

// Inside a sphere: every visible polygon is a back face.
Scene inside_sphere(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.camera.eye = {0, 0, 1};
  scene.camera.center = {0.3, 0.2, -1};
  scene.camera.fovy_deg = 70;
  scene.light_model.two_side = true;
  scene.lights = {attenuated(point({0.5, 0.5, 0}, gray(1), gray(1), gray(0.05)), 1, 0.2, 0.05),
                  spot({0, 0, 1}, {0, 0, -1}, 25, 4, rgb(0.5, 0.4, 0.1))};
  Object ball =
      object(sphere(32, 16, 3), {rotate(90, 1, 0, 0)}, shiny(rgb(0.9, 0.1, 0.1), gray(1), 10), s);
  ball.back_material = material(rgb(0.1, 0.1, 0.3), rgb(0.3, 0.5, 0.9), gray(0.8), 25);
  scene.objects = {ball, object(shape(ShapeKind::disk),
                                {translate(0, -0.6, -1.5), rotate(100, 1, 0, 0), scale(0.6)},
                                shiny(rgb(0.9, 0.9, 0.1), gray(0.5), 5), s)};
  scene.objects.back().back_material = material(gray(0.1), rgb(0.9, 0.3, 0.9));
  return scene;
}

Scene separate_specular(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.light_model.color_control = ColorControl::separate_specular;
  scene.light_model.ambient = rgb(0.1, 0.1, 0.3);
  scene.lights = {directional({1, 1, 1}, rgb(0.6, 0.6, 0.6), gray(1)),
                  point({-2, -1, 2}, rgb(0.2, 0.1, 0), rgb(1, 0.8, 0.3))};
  scene.objects = {
      object(sphere(24, 12, 0.8), {translate(-1, 0, 0)}, shiny(rgb(0.05, 0.05, 0.6), gray(1), 20),
             s),
      object(shape(ShapeKind::teapot), {translate(1, 0, 0), rotate(20, 1, 0, 0), scale(0.6)},
             shiny(rgb(0.6, 0.05, 0.05), gray(0.9), 90), s)};
  return scene;
}

Scene emission_only(ShadeModel s) {
  Scene scene = base_scene(s);  // lights: [] (only emission and global ambient)
  scene.light_model.ambient = rgb(0.3, 0.2, 0.1);
  scene.objects = {object(sphere(16, 8, 0.8), {translate(-1, 0, 0)},
                          material(gray(0.5), gray(0.8), gray(1), 10, rgb(0.1, 0.5, 0.2)), s),
                   object(shape(ShapeKind::cube), {translate(1, 0, 0), rotate(30, 1, 1, 0)},
                          material(rgb(1, 0, 1), gray(0), gray(0), 0, rgb(0.2, 0.2, 0.6)), s)};
  return scene;
}

// Light colours above 1 and below 0 are legal; only the sum is clamped.
Scene coloured_lights(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lights = {directional({1, 0.5, 1}, rgb(2.5, 0.2, 0.2), rgb(1.5, 0.5, 0.5)),
                  point({-2, 2, 2}, rgb(-0.5, 1, -0.3), rgb(0, 1, 0), rgb(0, 0.1, 0)),
                  directional({0, -1, 0.5}, rgb(0.1, 0.2, 1.5), rgb(-1, -1, 2))};
  scene.objects = {
      object(sphere(24, 12, 0.7), {translate(-1, 0.7, 0)}, shiny(gray(0.6), gray(0.8), 25), s),
      object(shape(ShapeKind::torus), {translate(0.8, 0.5, 0), rotate(50, 1, 0, 0), scale(0.7)},
             shiny(gray(0.5), gray(0.6), 10), s),
      object(shape(ShapeKind::cone), {translate(0, -1.2, 0), rotate(-80, 1, 0, 0), scale(0.7)},
             shiny(rgb(0.7, 0.7, 0.3), gray(0.4), 5), s)};
  return scene;
}

Scene overdriven(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lights = {directional({1, 1, 1}, gray(1.5), gray(1)),
                  directional({-1, 1, 1}, rgb(1.2, 0.8, 0.5), gray(1)),
                  point({0, -2, 2}, gray(2), gray(2))};
  scene.objects = {object(sphere(32, 16, 1.2), {}, shiny(rgb(0.8, 0.5, 0.3), gray(1), 8), s)};
  return scene;
}

// Lights in eye space move with the camera; the camera is off axis so that
// eye and world differ.
Scene eye_space_lights(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.camera.eye = {3, 2, 4};
  scene.camera.up = {0.1, 1, 0};
  Light headlight = attenuated(point({0, 0, 0}, gray(0.7), gray(1)), 1, 0.05, 0.01);
  Light torch = spot({0.5, 0, 0}, {-0.1, 0, -1}, 15, 5, rgb(0.8, 0.6, 0.2));
  Light sky = directional({0, 1, 0}, rgb(0.2, 0.2, 0.4), gray(0));
  for (Light* l : {&headlight, &torch, &sky}) l->space = LightSpace::eye;
  scene.lights = {headlight, torch, sky};
  scene.objects = {
      object(square(24, 24), centred_square(4, {rotate(-90, 1, 0, 0), translate(0, 0, -0.8)}),
             shiny(rgb(0.5, 0.5, 0.5), gray(0.6), 30), s),
      object(sphere(24, 12, 0.7), {}, shiny(rgb(0.7, 0.2, 0.7), gray(1), 60), s)};
  return scene;
}

// All eight lights, of every kind, one of them disabled... and then enabled
// in a second copy: the key changes, the equation must not.
Scene all_lights(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lights = {
      directional({1, 1, 1}, rgb(0.3, 0.1, 0.1), rgb(0.5, 0.2, 0.2)),
      directional({-1, 0.2, 0.5}, rgb(0.1, 0.3, 0.1), gray(0.3), gray(0.05)),
      point({2, 2, 2}, rgb(0.2, 0.2, 0.5), gray(0.6)),
      attenuated(point({-2, -2, 1}, rgb(0.8, 0.8, 0.2), gray(0.8)), 0.4, 0.1, 0.2),
      attenuated(point({0, 3, 0}, rgb(0.4, 0.1, 0.5), gray(0.5), rgb(0.05, 0, 0.05)), 1, 0.5, 0),
      spot({0, 0, 4}, {0, 0, -1}, 20, 10, rgb(0.5, 0.5, 0.5)),
      attenuated(spot({3, 0, 1}, {-1, 0, -0.3}, 45, 2, rgb(0.1, 0.6, 0.6)), 0.8, 0.1, 0.05),
      spot({-2, 3, 3}, {0.5, -0.8, -0.8}, 90, 0, rgb(0.3, 0.3, 0.1))};
  scene.lights[7].ambient = gray(0.1);
  scene.objects = {
      object(square(20, 20), centred_square(4, {translate(0, 0, -1)}),
             material(gray(0.2), gray(0.35), gray(0.3), 30), s),
      object(sphere(24, 12, 0.6), {translate(-0.8, 0.6, 0)}, shiny(gray(0.8), gray(1), 40), s),
      object(shape(ShapeKind::dodecahedron), {translate(0.9, -0.5, 0), scale(0.35)},
             shiny(gray(0.8), gray(0.5), 5), s)};
  return scene;
}

Scene disabled_lights(ShadeModel s) {
  Scene scene = all_lights(s);
  scene.lights[1].enabled = false;
  scene.lights[4].enabled = false;
  scene.lights[6].enabled = false;
  return scene;
}

Scene ortho_torus_teapot(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.width = 144;  // not square: the ortho box is given, the pixels stretch
  scene.camera.projection = Projection::ortho;
  scene.camera.left = -2.5, scene.camera.right = 2.5, scene.camera.bottom = -2,
  scene.camera.top = 2;
  scene.camera.eye = {1, 2, 5};
  scene.lights = {directional({1, 2, 2}, gray(0.9), gray(1)),
                  point({-2, 0, 2}, rgb(0.4, 0.2, 0.1), rgb(0.8, 0.4, 0.2))};
  scene.objects = {object(shape(ShapeKind::torus), {translate(-1.2, 0, 0), rotate(70, 1, 0, 0)},
                          shiny(rgb(0.2, 0.6, 0.6), gray(0.8), 30), s),
                   object(shape(ShapeKind::teapot), {translate(1.2, 0, 0), scale(0.8)},
                          shiny(rgb(0.6, 0.5, 0.2), gray(1), 70), s)};
  return scene;
}

Scene glu_shapes_wide(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.height = 112;
  scene.camera.fovy_deg = 90;
  scene.camera.eye = {0, 1, 3};
  scene.lights = {directional({1, 1, 1}, gray(0.8), gray(1)),
                  attenuated(point({0, 0, 2}, rgb(0.3, 0.3, 0.2), gray(0.4)), 0.5, 0.2, 0)};
  Shape cylinder = shape(ShapeKind::cylinder);
  cylinder.stacks = 3;
  Shape disk = shape(ShapeKind::disk);
  disk.inner_radius = 0.3, disk.loops = 3;
  Shape cone = shape(ShapeKind::cone);
  cone.stacks = 4, cone.slices = 12;
  scene.objects = {
      object(cylinder, {translate(-1.5, 0, 0), rotate(-70, 1, 0, 0), scale(0.6)},
             shiny(rgb(0.6, 0.2, 0.2), gray(0.8), 20), s),
      object(disk, {translate(0, 1, -0.5), rotate(-30, 1, 0, 0)},
             shiny(rgb(0.2, 0.6, 0.2), gray(0.8), 20), s),
      object(cone, {translate(1.5, -0.5, 0), rotate(-90, 1, 0, 0)},
             shiny(rgb(0.2, 0.2, 0.6), gray(0.8), 20), s),
      object(shape(ShapeKind::cube), {translate(0, -0.8, 0.5), rotate(30, 0, 1, 0), scale(0.8)},
             shiny(gray(0.6), gray(0.8), 20), s)};
  return scene;
}

// Normals by the inverse transpose: a non-uniform scale and a shear.
Scene skewed(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lights = {directional({0.5, 1, 1}, gray(1), gray(1)),
                  point({-2, -1, 2}, rgb(0.3, 0.3, 0.6), gray(0.5))};
  glm::dmat4 shear(1.0);
  shear[1][0] = 0.6;   // x += 0.6 y
  shear[2][1] = -0.3;  // y -= 0.3 z
  scene.objects = {object(sphere(32, 16), {translate(-1, 0, 0), scale(0.5, 1.3, 0.8)},
                          shiny(rgb(0.8, 0.3, 0.1), gray(1), 25), s),
                   object(shape(ShapeKind::icosahedron),
                          {translate(1, 0, 0), matrix(shear), scale(0.8, 0.6, 0.9)},
                          shiny(rgb(0.2, 0.5, 0.8), gray(1), 60), s)};
  return scene;
}

// w = 2 for a point light (divided out), and a directional spotlight (w = 0
// with a cone: no attenuation, but the spot factor still applies).
Scene homogeneous_lights(ShadeModel s) {
  Scene scene = base_scene(s);
  Light far_point = attenuated(point({2, 2, 4}, gray(0.9), gray(1)), 0.6, 0.05, 0.02);
  far_point.position = {2, 2, 4, 2};  // the point (1, 1, 2)
  Light beam = directional({0, 0, 1}, rgb(0.6, 0.3, 0.1), rgb(1, 0.5, 0));
  beam.spot_direction = {0, 0, -1};
  beam.spot_cutoff_deg = 45;
  beam.spot_exponent = 3;
  beam.constant_attenuation = 3;  // ignored: directional lights are not attenuated
  scene.lights = {far_point, beam};
  scene.objects = {object(square(12, 12), centred_square(4, {translate(0, 0, -1)}),
                          shiny(gray(0.6), gray(0.5), 10), s),
                   object(sphere(20, 10, 0.8), {}, shiny(rgb(0.3, 0.7, 0.3), gray(1), 35), s)};
  return scene;
}

Scene alpha_and_background(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.background = rgb(0.1, 0.2, 0.3, 0.5);
  scene.lights = {directional({1, 1, 1}, gray(1), gray(1))};
  Material glass = shiny(rgb(0.3, 0.6, 0.9, 0.35), gray(1), 50);
  scene.objects = {object(sphere(24, 12, 0.9), {translate(-0.9, 0, 0)}, glass, s),
                   object(shape(ShapeKind::octahedron), {translate(1, 0, 0)},
                          material(gray(0.2), rgb(0.9, 0.5, 0.1, 0.8)), s)};
  return scene;
}

// Flat shading of smooth normals: each triangle takes its last vertex's colour.
Scene coarse_sphere(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lights = {directional({1, 1, 2}, gray(1), gray(1)),
                  point({-2, -2, 1}, rgb(0.2, 0.2, 0.5), gray(0))};
  scene.objects = {object(sphere(10, 6, 1.4), {rotate(20, 1, 0, 0)},
                          shiny(rgb(0.7, 0.7, 0.7), gray(0.8), 15), s)};
  return scene;
}

// Two-sided lighting with separate specular, a back material with its own
// shininess (front 0, back 64) and emission.
Scene two_sided_separate(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.light_model.two_side = true;
  scene.light_model.color_control = ColorControl::separate_specular;
  scene.lights = {directional({0, 0.5, 1}, gray(0.8), gray(1)),
                  point({0, 0, -2}, rgb(0.5, 0.3, 0.1), gray(1))};
  Shape cone = shape(ShapeKind::cone);
  Object open = object(square(10, 10),
                       {translate(-1, 0, 0), rotate(130, 0, 1, 0), rotate(20, 1, 0, 0), scale(1.8),
                        translate(-0.5, -0.5, 0)},
                       material(gray(0.2), rgb(0.8, 0.8, 0.1), gray(0.7), 0), s);
  open.back_material = material(gray(0.1), rgb(0.2, 0.2, 0.8), gray(1), 64, rgb(0.1, 0, 0));
  Object tilted = object(cone, {translate(1.1, -0.6, 0), rotate(-60, 1, 0, 0)},
                         shiny(rgb(0.6, 0.3, 0.3), gray(0.5), 12), s);
  tilted.back_material = material(gray(0.3), gray(0.3), gray(0.9), 100);
  scene.objects = {open, tilted};
  return scene;
}

// GLUT's teapot is wound clockwise: under twoSide its outside is lit as back
// faces (blue) with frontFace "ccw", as front faces (the warm material) with
// "cw"; a square beside them, seen from its front, turns the other way.
Scene teapot_front_face(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.light_model.two_side = true;
  scene.lights = {directional({0.3, 0.6, 1}, gray(1), gray(1)),
                  point({0, 1, -3}, rgb(0.3, 0.2, 0.1), gray(0.4))};
  Object ccw = object(shape(ShapeKind::teapot), {translate(-1.1, 0.3, 0), rotate(20, 1, 0, 0), scale(0.5)},
                      shiny(rgb(0.8, 0.5, 0.2), gray(0.8), 30), s);
  ccw.back_material = material(gray(0.1), rgb(0.1, 0.2, 0.9), gray(0.5), 10);
  Object cw = ccw;
  cw.front_face = FrontFace::cw;
  cw.transform = {translate(1.1, 0.3, 0), rotate(20, 1, 0, 0), scale(0.5)};
  Object square_cw = cw;
  square_cw.shape = square(4, 4);
  square_cw.transform = {translate(-0.5, -1.5, 0), scale(1, 0.7, 1)};
  scene.objects = {ccw, cw, square_cw};
  return scene;
}

// GL_LIGHTING disabled: each object its front diffuse (alpha too), on both
// sides, whatever its emission, the lights, two-sided lighting or the shade model.
Scene lighting_off(ShadeModel s) {
  Scene scene = base_scene(s);
  scene.lighting = false;
  scene.light_model.two_side = true;
  scene.light_model.ambient = rgb(0.3, 0.2, 0.1);
  scene.lights = {directional({0.3, 0.6, 1}, gray(1), gray(1))};
  scene.background = rgb(0.1, 0.1, 0.2, 0.5);
  Object ball = object(sphere(24, 12, 0.8), {translate(-1, 0, 0)},
                       material(gray(0.5), rgb(0.2, 0.6, 0.4, 0.6), gray(1), 10, rgb(0.5, 0, 0)), s);
  Object back = object(square(4, 4), {translate(1, 0, 0), rotate(160, 0, 1, 0), translate(-0.5, -0.5, 0)},
                       material(gray(0.2), rgb(1.4, -0.2, 0.8)), s);
  back.back_material = material(gray(0.1), rgb(0.1, 0.8, 0.2));
  scene.objects = {ball, back};
  return scene;
}

}  // namespace

std::vector<ConformanceCase> hand_picked_cases() {
  const std::vector<std::pair<std::string, Builder>> builders = {
      {"jewel-and-ball", jewel_and_ball},
      {"glut-solids", glut_solids},
      {"shininess-0",
       [](ShadeModel s) {
         return material_study(s, {0, 0, 0}, gray(0.5));
       }},
      {"shininess-128",
       [](ShadeModel s) {
         return material_study(s, {1, 20, 128}, gray(1));
       }},
      {"point-light", [](ShadeModel s) { return point_light(s, false); }},
      {"attenuation", [](ShadeModel s) { return point_light(s, true); }},
      {"spot-square-1x1", [](ShadeModel s) { return spot_square(s, 1, 30, 8); }},
      {"spot-square-32x32", [](ShadeModel s) { return spot_square(s, 32, 30, 8); }},
      {"spot-square-shininess-0", [](ShadeModel s) { return spot_square(s, 32, 40, 4, 0); }},
      {"attenuated-square-shininess-0", attenuated_square},
      {"spot-exponent-100", [](ShadeModel s) { return spot_square(s, 32, 60, 100); }},
      {"spot-cutoff-90", [](ShadeModel s) { return spot_square(s, 24, 90, 2); }},
      {"spot-cutoff-5", [](ShadeModel s) { return spot_square(s, 32, 5, 0); }},
      {"local-viewer", [](ShadeModel s) { return viewer(s, true); }},
      {"infinite-viewer", [](ShadeModel s) { return viewer(s, false); }},
      {"two-sided-squares", [](ShadeModel s) { return two_sided_squares(s, true); }},
      {"one-sided-squares", [](ShadeModel s) { return two_sided_squares(s, false); }},
      {"inside-sphere", inside_sphere},
      {"separate-specular", separate_specular},
      {"two-sided-separate-specular", two_sided_separate},
      {"emission-only", emission_only},
      {"coloured-lights", coloured_lights},
      {"overdriven", overdriven},
      {"eye-space-lights", eye_space_lights},
      {"all-8-lights", all_lights},
      {"disabled-lights", disabled_lights},
      {"ortho-torus-teapot", ortho_torus_teapot},
      {"glu-shapes-wide-fov", glu_shapes_wide},
      {"skewed-normals", skewed},
      {"homogeneous-lights", homogeneous_lights},
      {"alpha-and-background", alpha_and_background},
      {"coarse-sphere", coarse_sphere},
      {"teapot-front-face-cw", teapot_front_face},
      {"lighting-off", lighting_off},
  };
  std::vector<ConformanceCase> cases;
  for (ShadeModel shade : {ShadeModel::flat, ShadeModel::smooth}) {
    const std::string suffix = shade == ShadeModel::flat ? "flat" : "smooth";
    for (const auto& [name, build] : builders)
      cases.push_back({name + "-" + suffix, "hand-" + suffix, build(shade)});
  }
  return cases;
}

}  // namespace glint::test
