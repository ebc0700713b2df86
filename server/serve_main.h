// `glint serve`: the HTTP/JSON rendering service (issue 3).
#pragma once

namespace glint {

int run_serve_command(int argc, char** argv);

}  // namespace glint
