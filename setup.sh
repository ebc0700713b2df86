#!/usr/bin/env bash
# glint's two setup commands (run as root on Debian 12):
#   ./setup.sh serve   install what is missing, build, start the service + web page on 127.0.0.1:8080
#   ./setup.sh test    install what is missing, build, run every test
# Extra arguments after `serve` go to `glint serve` (e.g. --port 9000).
set -euo pipefail
cd "$(dirname "$0")"

# Debian 12 packages: the build, the headless GL stack (Mesa's llvmpipe via
# EGL), and the test tools.
PACKAGES=(
  build-essential cmake pkg-config git ca-certificates
  libcpp-httplib-dev nlohmann-json3-dev libglm-dev libopenimageio-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libglu1-mesa-dev freeglut3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libdeflate-dev libssl-dev
)
TEST_PACKAGES=(curl chromium nginx python3 procps)  # procps: pgrep, for the scale-out test
# Node.js for the browser tests: Debian's nodejs and npm only where no node is
# installed (a newer Node with its own npm conflicts with Debian's npm).
command -v node >/dev/null 2>&1 || TEST_PACKAGES+=(nodejs npm)

install_packages() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
}

build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build build -j"$(nproc)"
}

case "${1:-}" in
  serve)
    shift
    install_packages "${PACKAGES[@]}"
    build
    exec build/server/glint serve --host 127.0.0.1 --port 8080 --web-root web "$@"
    ;;
  test)
    install_packages "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"
    build
    status=0
    ctest --test-dir build --output-on-failure --timeout 900 -j2 || status=1
    GLINT_BIN="$PWD/build/server/glint" tests/web/run.sh || status=1
    GLINT_BIN="$PWD/build/server/glint" tests/deploy/scale_out_test.sh || status=1
    exit $status
    ;;
  *)
    echo "usage: $0 serve [glint serve flags] | test" >&2
    exit 2
    ;;
esac
