#!/usr/bin/env bash
# Installs the Debian 12 packages ptvk needs (as root, or with sudo), then
# configures and builds the Release tree in build/. Idempotent: when every
# package is present it skips apt entirely, and ninja rebuilds only what
# changed.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  mesa-vulkan-drivers libvulkan-dev vulkan-tools vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools glslc
  libglfw3-dev libglm-dev libtinygltf-dev libopenexr-dev libimath-dev
  nlohmann-json3-dev libstb-dev zlib1g-dev libnetcdf-dev libgtest-dev
  xvfb xauth cmake ninja-build g++ pkg-config
  clang libclang-rt-14-dev
  python3-matplotlib python3-numpy imagemagick
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR=${PTVK_BUILD_DIR:-build}
EXTRA=()
[ "${CI:-}" = "true" ] && EXTRA+=(-DPTVK_WERROR=ON)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${EXTRA[@]}" > /dev/null
cmake --build "$BUILD_DIR"
