#!/usr/bin/env bash
# Orogen's one entry point for developers and CI.
#   ./build.sh run [ARGS...]   install missing Debian packages, build Release into build/, start orogen
#   ./build.sh test            install, build Release (build/) and ASan+UBSan (build/asan/), run every test
#   ./build.sh bench [FILTER]  install, build Release, run the Google Benchmark programs
#   ./build.sh build           install and build Release only
# Re-running is incremental: packages already installed are not touched, builds are incremental.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
ROOT=$PWD

# The one list of Debian 12 packages Orogen needs to build, run and test.
PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libtbb-dev libhwy-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libtinyxml2-dev libopenimageio-dev libtinygltf-dev libpng-dev libtiff-dev libopenexr-dev libdeflate-dev libxxhash-dev
  libglm-dev libvulkan-dev glslang-tools mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  libglfw3-dev libimgui-dev libx11-dev libxext-dev libxrandr-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth python3
  blender
  libgdal-dev gdal-bin parallel slurm-wlm munge python3-yaml
  python-matplotlib-data libfftw3-dev
  pybind11-dev python3-dev python3-numpy
)

# Installed when the distribution has them; their tests say they are skipped otherwise (Blender: the add-on's
# test, tests/blender).
OPTIONAL_PACKAGES=(blender)

JOBS=$(nproc 2>/dev/null || echo 2)

log() { printf '\033[1m==> %s\033[0m\n' "$*" >&2; }

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "error: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" apt-get update -qq
  local wanted=()
  for p in "${missing[@]}"; do
    if [[ " ${OPTIONAL_PACKAGES[*]} " == *" $p "* ]] && ! apt-cache show "$p" >/dev/null 2>&1; then
      log "package $p is not available here: skipping it (its tests will say they are skipped)"
      continue
    fi
    wanted+=("$p")
  done
  missing=("${wanted[@]}")
  [ ${#missing[@]} -eq 0 ] && return 0
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build_release() {
  log "building Release into build/"
  cmake -S "$ROOT" -B "$ROOT/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$ROOT/build" -j "$JOBS"
}

build_asan() {
  # The orogen binary too, without the renderer and the editor (`orogen render` and the editor say they are not
  # built): the CLI fuzz test (tests/app/cli_fuzz.cmake) runs generate, analyze, compare and verify under the
  # sanitizers.
  log "building the core and io tests and orogen (no renderer, no editor) with AddressSanitizer + UndefinedBehaviorSanitizer into build/asan/"
  cmake -S "$ROOT" -B "$ROOT/build/asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOROGEN_SANITIZE=ON \
    -DOROGEN_WITH_RENDER=OFF -DOROGEN_WITH_UI=OFF -DOROGEN_WITH_APP=ON -DOROGEN_WITH_BENCH=OFF -DOROGEN_WITH_PYTHON=OFF >/dev/null
  cmake --build "$ROOT/build/asan" -j "$JOBS"
}

cmd=${1:-run}
[ $# -gt 0 ] && shift
case "$cmd" in
  build)
    install_packages
    build_release
    ;;
  run)
    install_packages
    build_release
    if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ "$#" -eq 0 ]; then
      log "no display found (DISPLAY and WAYLAND_DISPLAY are unset): rendering the default terrain headless"
      exec "$ROOT/build/orogen" render -o "$ROOT/orogen-default.png"
    fi
    exec "$ROOT/build/orogen" "$@"
    ;;
  test)
    install_packages
    build_release
    build_asan
    export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
    status=0
    log "ctest: Release tree (unit, CLI, render, GUI smoke)"
    ctest --test-dir "$ROOT/build" --output-on-failure -j "$JOBS" --timeout 900 || status=1
    log "ctest: sanitizer tree (core and io, and the CLI fuzz test, under ASan + UBSan)"
    # intercept_tls_get_addr=0: GCC 12's LeakSanitizer misreads the dynamic TLS of a dlopen'ed library on
    # Debian 12's glibc (a DTLS range starting at 0x1f90) and its tracer segfaults after the tests pass
    # (google/sanitizers#1409); the EXR import loads liborogen_oiio.so. Leaks are still checked, only dynamic
    # TLS blocks are not scanned as roots.
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir "$ROOT/build/asan" --output-on-failure -j "$JOBS" --timeout 900 || status=1
    [ $status -eq 0 ] && log "all tests passed" || log "TESTS FAILED"
    exit $status
    ;;
  bench)
    install_packages
    build_release
    for b in "$ROOT"/build/bench/*_bench; do
      log "$(basename "$b")"
      "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true ${1:+--benchmark_filter="$1"}
    done
    ;;
  *)
    echo "usage: ./build.sh [run [ARGS...] | test | bench [FILTER] | build]" >&2
    exit 2
    ;;
esac
