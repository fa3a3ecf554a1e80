#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds, and runs the sample or the tests.
#   ./setup.sh run    install what is missing, build, render the animated sample
#                     game scene to out/demo/ (numbered PNGs, a contact sheet,
#                     comparison sheets with the environment map and the Embree
#                     reference, and an MP4 when ffmpeg is installed)
#   ./setup.sh test   install what is missing, build, run the whole test suite
#   ./setup.sh build  install what is missing and build only
#   ./setup.sh sanitize  build in build-sanitize/ with AddressSanitizer and
#                     UndefinedBehaviorSanitizer (SPECULAR_SANITIZE) and run the
#                     whole test suite there; any report fails its test
#   ./setup.sh fuzz   build the libFuzzer targets with clang in build-fuzz/
#                     (SPECULAR_FUZZ) and replay their seed corpus, reproducers
#                     of past findings included (what CI gates on)
#   ./setup.sh fuzz-hunt  the same build, then mutate for FUZZ_SECONDS (default
#                     300) per target: a hunt for new findings before landing
set -euo pipefail
cd "$(dirname "$0")"

# Every dependency is a Debian package (see third_party_notes/).
PACKAGES=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev libvulkan-volk-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libtinygltf-dev libopenexr-dev libembree-dev
  libgtest-dev libgmock-dev libbenchmark-dev libstb-dev nlohmann-json3-dev
  libglfw3-dev  # specular demo --window only (its own executable)
)
# Only `sanitize` and `fuzz` need these: clang with libFuzzer and its sanitizer
# runtimes (GCC's come with g++), and llvm-symbolizer for file:line in reports.
SANITIZER_PACKAGES=(clang libclang-rt-14-dev llvm)
BUILD_DIR=${BUILD_DIR:-build}
SANITIZE_DIR=${SANITIZE_DIR:-build-sanitize}
FUZZ_DIR=${FUZZ_DIR:-build-fuzz}
FUZZ_SECONDS=${FUZZ_SECONDS:-300}
LAVAPIPE_ICD=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json

install_packages() {
  local missing=()
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

build() {
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPECULAR_WERROR=ON
  cmake --build "$BUILD_DIR" -j "$(nproc)"
}

# Sanitized builds: -O1 with line tables (-g1) names file and line in reports
# and compiles in half the time of -O2 -g (instrumented code costs 2 to 3.5
# times the Release compile); only what ctest or the fuzz run needs is built.
SANITIZED_FLAGS="-O1 -g1 -DNDEBUG"
build_sanitized() {
  cmake -S . -B "$SANITIZE_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPECULAR_SANITIZE=ON \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="$SANITIZED_FLAGS" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$SANITIZED_FLAGS"
  cmake --build "$SANITIZE_DIR" -j "$(nproc)" --target specular_tests
}

build_fuzzers() {
  cmake -S . -B "$FUZZ_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPECULAR_FUZZ=ON \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="$SANITIZED_FLAGS" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$SANITIZED_FLAGS"
  cmake --build "$FUZZ_DIR" -j "$(nproc)" --target specular_fuzzers
}

# Without a GPU, Debian's Intel and Radeon ICDs only fail; prefer lavapipe then.
use_lavapipe_without_gpu() {
  if [ -z "${VK_ICD_FILENAMES:-}" ] && [ ! -e /dev/dri/renderD128 ] && [ ! -e /dev/nvidia0 ]; then
    export VK_ICD_FILENAMES=$LAVAPIPE_ICD
  fi
}

case "${1:-}" in
  run)
    install_packages "${PACKAGES[@]}"
    build
    use_lavapipe_without_gpu
    mkdir -p out
    "$BUILD_DIR/bin/specular" demo --first 60 --frames 120 --size 480x270 --compare --out out/demo
    echo "setup: wrote out/demo/ (frame_*.png, contact_sheet.png, compare_*.png; demo.mp4 with ffmpeg)"
    ;;
  test)
    install_packages "${PACKAGES[@]}"
    build
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
    ;;
  build)
    install_packages "${PACKAGES[@]}"
    build
    ;;
  sanitize)
    install_packages "${PACKAGES[@]}" "${SANITIZER_PACKAGES[@]}"
    build_sanitized
    ctest --test-dir "$SANITIZE_DIR" --output-on-failure -j "$(nproc)"
    ;;
  fuzz)
    install_packages "${PACKAGES[@]}" "${SANITIZER_PACKAGES[@]}"
    build_fuzzers
    tests/fuzz/run_fuzzers.sh "$FUZZ_DIR" replay
    ;;
  fuzz-hunt)
    install_packages "${PACKAGES[@]}" "${SANITIZER_PACKAGES[@]}"
    build_fuzzers
    tests/fuzz/run_fuzzers.sh "$FUZZ_DIR" "$FUZZ_SECONDS"
    ;;
  *)
    echo "usage: ./setup.sh run|test|build|sanitize|fuzz|fuzz-hunt" >&2
    exit 2
    ;;
esac
