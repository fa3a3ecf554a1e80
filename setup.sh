#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds, and runs the sample or the tests.
#   ./setup.sh run    install what is missing, build, render the sample scene to out/
#                     (exact reflections, plus a sheet comparing them with the
#                     environment map and the Embree reference)
#   ./setup.sh test   install what is missing, build, run the whole test suite
#   ./setup.sh build  install what is missing and build only
set -euo pipefail
cd "$(dirname "$0")"

# Every dependency is a Debian package (see third_party_notes/).
PACKAGES=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libtinygltf-dev libopenexr-dev libembree-dev
  libgtest-dev libgmock-dev libbenchmark-dev libstb-dev nlohmann-json3-dev
)
BUILD_DIR=${BUILD_DIR:-build}
LAVAPIPE_ICD=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json

install_packages() {
  local missing=()
  for package in "${PACKAGES[@]}"; do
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

# Without a GPU, Debian's Intel and Radeon ICDs only fail; prefer lavapipe then.
use_lavapipe_without_gpu() {
  if [ -z "${VK_ICD_FILENAMES:-}" ] && [ ! -e /dev/dri/renderD128 ] && [ ! -e /dev/nvidia0 ]; then
    export VK_ICD_FILENAMES=$LAVAPIPE_ICD
  fi
}

case "${1:-}" in
  run)
    install_packages
    build
    use_lavapipe_without_gpu
    mkdir -p out
    "$BUILD_DIR/bin/specular" render --scene builtin --size 1024x768 --out out/sample.exr
    "$BUILD_DIR/bin/specular" render --scene builtin --size 1024x768 --out out/sample.png
    "$BUILD_DIR/bin/specular" render --scene builtin --size 512x512 --compare --out out/compare.png
    echo "setup: wrote out/sample.exr, out/sample.png and out/compare.png"
    ;;
  test)
    install_packages
    build
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)"
    ;;
  build)
    install_packages
    build
    ;;
  *)
    echo "usage: ./setup.sh run|test|build" >&2
    exit 2
    ;;
esac
