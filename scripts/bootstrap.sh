#!/usr/bin/env bash
# Shared by ./run and ./test: install the Debian packages pcphong needs (only those missing),
# then configure and build with CMake (Release, Ninja) into build/. With --test, also what the
# tests need beyond the build: Debian's chromium (the report's browser test), python3 (its driver),
# and dpkg-dev and file (cpack -G DEB finds the package's library dependencies with them).
# Checked on fresh Debian 12 and 13 (scripts/check-distro.sh, docs/ci.md).
#
# Exit codes: 0 built; 10 the set-up failed (a package missing or not installable, configure or
# build failed). ./run and ./test pass 10 on; it is no verdict's code (README, "Exit codes").
set -uo pipefail
readonly SETUP_FAILED=10
fail() {
  echo "pcphong set-up failed: $*" >&2
  exit "$SETUP_FAILED"
}

PACKAGES=(
  cmake ninja-build gcc g++ pkg-config help2man
  libglm-dev libtinygltf-dev libpng-dev libjpeg-dev libopenexr-dev nlohmann-json3-dev libcli11-dev zlib1g-dev libhwy-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  googletest libgtest-dev libbenchmark-dev
  clang libclang-rt-dev
)
# Installed where the distribution has them: Mesa 25.1 removed OSMesa (Debian unstable has no
# libosmesa6-dev), and without it the reference renders through EGL alone.
OPTIONAL=(libosmesa6-dev)
if [ "${1:-}" = --test ]; then
  PACKAGES+=(chromium python3 dpkg-dev file)
fi

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
available() { [ -n "$(apt-cache policy "$1" 2>/dev/null | sed -n 's/^ *Candidate: //p' | grep -v '(none)')" ]; }

missing=()
for p in "${PACKAGES[@]}"; do
  installed "$p" || missing+=("$p")
done
optional=()
for p in "${OPTIONAL[@]}"; do
  installed "$p" || optional+=("$p")
done

if [ ${#missing[@]} -gt 0 ] || [ ${#optional[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    if [ ${#missing[@]} -gt 0 ]; then
      echo "pcphong needs these Debian packages: ${missing[*]}" >&2
      echo "Run as root:  apt-get update && apt-get install -y ${missing[*]}" >&2
      fail "packages missing"
    fi
  else
    # The package lists are refreshed only when something required is missing: an optional
    # package the distribution lacks must not cost an update on every run.
    if [ ${#missing[@]} -gt 0 ]; then
      apt-get update -qq || fail "apt-get update"
    fi
    for p in "${optional[@]}"; do
      if available "$p"; then missing+=("$p"); else echo "($p is not packaged here: building without it)"; fi
    done
    if [ ${#missing[@]} -gt 0 ]; then
      echo "Installing: ${missing[*]}"
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null ||
        fail "apt-get install ${missing[*]}"
    fi
  fi
fi

cd "$(dirname "$0")/.." || fail "no source tree"
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null || fail "cmake configure (build/)"
fi
cmake --build build --parallel "$(nproc)" || fail "cmake --build build"
