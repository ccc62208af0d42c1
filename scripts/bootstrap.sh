#!/usr/bin/env bash
# Shared by ./run and ./test: install the Debian packages pcphong needs (only those missing),
# then configure and build with CMake (Release, Ninja) into build/. With --test, also what the
# tests need beyond the build: Debian's chromium (the report's browser test), python3 (its driver),
# and dpkg-dev and file (cpack -G DEB finds the package's library dependencies with them).
set -euo pipefail

PACKAGES=(
  cmake ninja-build gcc g++ pkg-config
  libglm-dev libtinygltf-dev libpng-dev libopenexr-dev nlohmann-json3-dev libcli11-dev zlib1g-dev libhwy-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  googletest libgtest-dev libbenchmark-dev
  clang libclang-rt-14-dev
)
if [ "${1:-}" = --test ]; then
  PACKAGES+=(chromium python3 dpkg-dev file)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  line="apt-get update && apt-get install -y ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "pcphong needs these Debian packages: ${missing[*]}" >&2
    echo "Run as root:  $line" >&2
    exit 1
  fi
  echo "Installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi

cd "$(dirname "$0")/.."
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build build --parallel "$(nproc)"
