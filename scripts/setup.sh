#!/usr/bin/env bash
# Installs the Debian 12 packages ptvk needs (as root, or with sudo), makes
# the project's Python virtual environment (.venv: Debian's Python 3.11 and
# the PyPI packages the module builds and is tested with), configures and
# builds the Release tree in build/ (the ptvk binary, the tests and the
# Python module ptvk._core), and installs the module into .venv. Idempotent:
# when every package is present it skips apt entirely, pip finds its
# packages already there, and ninja rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  mesa-vulkan-drivers libvulkan-dev vulkan-tools vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools glslc
  libglfw3-dev libglm-dev libtinygltf-dev libopenexr-dev libimath-dev
  nlohmann-json3-dev libstb-dev zlib1g-dev libnetcdf-dev libgtest-dev
  xvfb xauth cmake ninja-build g++ pkg-config
  clang libclang-rt-14-dev
  python3-matplotlib python3-numpy python3-pil imagemagick
  python3-venv python3-dev ccache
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

# The Python module's environment (Debian's system Python refuses global
# installs): build tools for the module, numpy, and what its tests and
# examples use (pytest, matplotlib, meshio, pyvista), from PyPI.
VENV=$(realpath -m "${PTVK_VENV:-.venv}")
[ -x "$VENV/bin/python" ] || /usr/bin/python3 -m venv "$VENV"
"$VENV/bin/python" -m pip install -q --disable-pip-version-check \
  nanobind scikit-build-core numpy pytest matplotlib meshio pyvista

BUILD_DIR=${PTVK_BUILD_DIR:-build}
EXTRA=()
[ "${CI:-}" = "true" ] && EXTRA+=(-DPTVK_WERROR=ON)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPTVK_PYTHON=ON \
  -DPython_EXECUTABLE="$VENV/bin/python" "${EXTRA[@]}" > /dev/null
cmake --build "$BUILD_DIR"
# `pip install .` into the environment, reusing that build folder (nothing
# is compiled again; pyproject.toml builds only the module's target).
CMAKE_GENERATOR=Ninja "$VENV/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation \
  --no-deps --config-settings=build-dir="$BUILD_DIR" .
