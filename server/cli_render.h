// `glint render` and `glint info`: the renderer from the command line.
#pragma once

namespace glint {

// glint render [scene.json | -] [--preset NAME] [-o out.png] [--format png|png16|exr]
//              [--width N] [--height N] [--png-compression 0-9] [--print-scene]
//              [--egl surfaceless|device|auto]
int run_render_command(int argc, char** argv);

// glint explain [scene.json | -] [--preset NAME] --at X,Y [--json]: every term of the
// lighting equation at one pixel (server/cli_explain.cpp).
int run_explain_command(int argc, char** argv);

// glint presets: each preset's name, title and description.
int run_presets_command(int argc, char** argv);

// glint info [--json] [--egl ...]: EGL platform, GL vendor/renderer/version, limits.
int run_info_command(int argc, char** argv);

}  // namespace glint

#include <nlohmann/json.hpp>

#include "api/limits.h"
#include "renderer/renderer.h"

namespace glint {

// What `glint info --json` prints and GET /v1/info serves: the EGL platform,
// GL strings and the limits in force.
nlohmann::json info_json(const GlInfo& gl, const Limits& limits);

}  // namespace glint
