#!/usr/bin/env bash
# glint's two setup commands (run as root on Debian 12):
#   ./setup.sh serve   install what is missing, build, start the service + web page on 127.0.0.1:8080
#   ./setup.sh test    install what is missing, build, run every test and CI stage
# Extra arguments after `serve` go to `glint serve` (e.g. --port 9000).
#   ./setup.sh stage NAME...   one or more of test's later stages alone:
#                              release, asan, fuzz (fuzz needs asan's build)
set -euo pipefail
cd "$(dirname "$0")"

# Debian 12 packages: the build, the headless GL stack (Mesa's llvmpipe via
# EGL), and the test tools.
PACKAGES=(
  build-essential cmake pkg-config git ca-certificates
  libcpp-httplib-dev nlohmann-json3-dev libglm-dev libopenimageio-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libglu1-mesa-dev freeglut3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libdeflate-dev libssl-dev
  libassimp-dev
)
# procps: pgrep, for the scale-out test; clang and libclang-rt-14-dev: the
# asan stage's ASan + UBSan build and its libFuzzer targets (Debian's clang 14).
# assimp-testmodels: real model files for the model import tests (docs/MODELS.md).
# python3-yaml: tests/deploy/k8s_models_check.py reads the rendered manifests.
TEST_PACKAGES=(curl chromium nginx python3 python3-yaml procps clang libclang-rt-14-dev assimp-testmodels)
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

# The dev preset (CMakePresets.json): RelWithDebInfo in build/, warnings are
# errors. A packager's build is the release preset, where they are not.
build() {
  cmake --preset dev >/dev/null
  cmake --build --preset dev -j"$(nproc)"
}

# CI's stages after the dev build's tests. Each has a budget (seconds on 2
# free cores) that it prints beside its time, and a hard cap of twice that,
# so that CI stays under 30 minutes in all.
run_stage() {
  local name=$1 budget=$2 start=$SECONDS rc=0
  echo "== stage $name (budget ${budget} s)"
  timeout --kill-after=10 $((budget * 2)) "$0" _stage "$name" || rc=$?
  local took=$((SECONDS - start)) note=""
  ((took <= budget)) || note=" OVER BUDGET"
  ((rc != 124)) || note+=" (killed at the cap, $((budget * 2)) s)"
  echo "== stage $name: $([[ $rc == 0 ]] && echo passed || echo "FAILED ($rc)") in ${took} s (budget ${budget} s)$note"
  return "$rc"
}

# Release (-O3, -Werror off, as packagers build): glint only, then every
# preset rendered by it must be byte for byte the dev build's image.
stage_release() {
  cmake --preset release >/dev/null
  cmake --build --preset release -j"$(nproc)"
  [[ -x build/server/glint ]] || { echo "release: needs the dev build's build/server/glint to compare with"; return 1; }
  local dir name failed=0
  dir=$(mktemp -d /tmp/glint-release.XXXXXX)
  for name in sphere teddy-bear light-types; do
    build-rel/server/glint render --preset "$name" -o "$dir/$name-release.png" &&
      build/server/glint render --preset "$name" -o "$dir/$name-dev.png" &&
      cmp -s "$dir/$name-release.png" "$dir/$name-dev.png" &&
      [[ $(head -c 8 "$dir/$name-release.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
      { echo "release: preset $name: not the dev build's PNG"; failed=1; }
  done
  rm -rf "$dir"
  ((failed == 0)) && echo "release: 3 presets rendered, byte for byte the dev build's"
}

# ASan + UBSan (clang, the asan preset) in CI, on a bounded share: every
# parser and validator test (api_tests), the fuzzers' committed corpora
# replayed (the scene parser, and the HTTP request path through
# HttpServer::serve_buffer), and the server, its render workers and the CLI
# built with ASan + UBSan and driven by the dev build's HTTP-layer and CLI
# tests (GLINT_TEST_BINARY): every report of any process they start lands in
# a log folder, which must stay empty. Leaks are checked everywhere (Mesa's
# own allocations are suppressed by cmake/lsan.supp). The renderer's edge
# tests and the rest of server_tests under ASan: `./setup.sh stage asan-full`.
ASAN_ENV=(
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
  LSAN_OPTIONS=suppressions=$PWD/cmake/lsan.supp:print_suppressions=0
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
)
# Less one: the import budget's refusal (RLIMIT_DATA) is ASan's own allocator
# failing to map, which it reports and aborts on; the dev build tests it.
ASAN_SERVER_SUITES='Http*:Cli*:Readme*:ServeOptions*:Protocol*:-HttpModelLimits.AnImportPastItsMemory*'
# server_tests from the dev build against build-asan's glint; reports of its
# children go to a log folder, which must stay empty.
asan_server_tests() {
  local filter=$1 logs rc=0
  logs=$(mktemp -d /tmp/glint-asan-logs.XXXXXX)
  env "${ASAN_ENV[@]/%/:log_path=$logs/report}" GLINT_TEST_BINARY="$PWD/build-asan/server/glint" \
    build/tests/server_tests --gtest_brief=1 --gtest_filter="$filter" || rc=1
  if compgen -G "$logs/report*" >/dev/null; then
    echo "asan: sanitizer reports from the server, its workers or the CLI:"
    cat "$logs"/report*
    rc=1
  fi
  rm -rf "$logs"
  return "$rc"
}
stage_asan() {
  cmake --preset asan >/dev/null
  cmake --build build-asan -j"$(nproc)" --target api_tests fuzz_scene fuzz_http glint
  local rc=0
  env "${ASAN_ENV[@]}" build-asan/tests/api_tests --gtest_brief=1 || rc=1
  env "${ASAN_ENV[@]}" ctest --test-dir build-asan --output-on-failure -R '^fuzz_(scene|http)_corpus' || rc=1
  [[ -x build/tests/server_tests ]] || { echo "asan: needs the dev build's build/tests/server_tests"; return 1; }
  asan_server_tests "$ASAN_SERVER_SUITES" || rc=1
  return "$rc"
}
stage_asan-full() {
  cmake --preset asan >/dev/null
  cmake --build build-asan -j"$(nproc)" --target glint api_tests server_tests renderer_edge_tests fuzz_scene fuzz_http
  local rc=0
  env "${ASAN_ENV[@]}" build-asan/tests/server_tests --gtest_brief=1 || rc=1
  env "${ASAN_ENV[@]}" build-asan/tests/api_tests --gtest_brief=1 || rc=1
  [[ -x build/tests/server_tests ]] && { asan_server_tests '*' || rc=1; }
  env "${ASAN_ENV[@]}" build-asan/renderer_edge_tests --gtest_brief=1 || rc=1
  env "${ASAN_ENV[@]}" ctest --test-dir build-asan --output-on-failure -R '^fuzz_(scene|http)_corpus' || rc=1
  return "$rc"
}

# Each libFuzzer target for a bounded time from the committed corpus (new
# inputs go to build-asan/fuzz/corpus-*, findings to build-asan/fuzz/findings).
stage_fuzz() {
  local target pids=() rc=0
  mkdir -p build-asan/fuzz/findings
  local targets=(${GLINT_FUZZ_TARGETS:-scene})
  for target in "${targets[@]}"; do
    mkdir -p "build-asan/fuzz/corpus-$target"
    env "${ASAN_ENV[@]}" "build-asan/fuzz/fuzz_$target" -max_total_time="${GLINT_FUZZ_SECONDS:-60}" \
      -rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1 -dict="fuzz/$target.dict" \
      -artifact_prefix="build-asan/fuzz/findings/$target-" \
      "build-asan/fuzz/corpus-$target" "fuzz/corpus/$target" >"build-asan/fuzz/fuzz_$target.log" 2>&1 &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || rc=1; done
  for target in "${targets[@]}"; do
    grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)|^==[0-9]+==ERROR|^SUMMARY|^Done' "build-asan/fuzz/fuzz_$target.log" |
      sed "s/^/fuzz_$target: /"
  done
  ((rc == 0)) || { echo "fuzz: a finding; see build-asan/fuzz/fuzz_*.log and build-asan/fuzz/findings/"; return 1; }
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
    run_stage release 240 || status=1
    run_stage asan 900 || status=1
    export GLINT_FUZZ_SECONDS=${GLINT_FUZZ_SECONDS:-45} GLINT_FUZZ_TARGETS=${GLINT_FUZZ_TARGETS:-"scene http"}
    run_stage fuzz 150 || status=1
    exit $status
    ;;
  _stage)  # run_stage's child, under its timeout
    "stage_$2"
    ;;
  stage)
    shift
    (($#)) || { echo "usage: $0 stage release|asan|fuzz..." >&2; exit 2; }
    install_packages "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"
    status=0
    for name in "$@"; do
      case $name in
        release) run_stage release 240 || status=1 ;;
        asan) run_stage asan 900 || status=1 ;;
        asan-full) run_stage asan-full 3600 || status=1 ;;
        fuzz) run_stage fuzz 150 || status=1 ;;
        *) echo "unknown stage $name (release, asan, asan-full, fuzz)" >&2; exit 2 ;;
      esac
    done
    exit $status
    ;;
  *)
    echo "usage: $0 serve [glint serve flags] | test | stage release|asan|fuzz..." >&2
    exit 2
    ;;
esac
