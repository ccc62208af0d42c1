#!/usr/bin/env bash
# Instructions per shaded pixel of the CPU renderer's raster stage (span ends, t_w, shading,
# framebuffer: everything under raster_bands), per model, counted by callgrind: a cost that does
# not move with the machine's load. Usage: scripts/callgrind_models.sh [SCENE] [WxH] [MODELS]
# Defaults: corridor 640x480 and every model. One thread; the SIMD target is AVX2 (valgrind 3.19
# decodes no AVX-512, and Highway then picks AVX2), so counts are AVX2's.
set -euo pipefail
scene=${1:-corridor}
size=${2:-640x480}
models=${3:-exact,plane,affine,quadratic,piecewise,cubic,subdiv:8,subdiv:16,newton,minimax:2,minimax:3,adaptive:0.5}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v valgrind >/dev/null || { echo "valgrind is not installed (apt-get install valgrind)" >&2; exit 1; }
# libhwy 1.0.3 reads the time-stamp counter with RDTSCP when it is loaded
# (hwy::platform::TimerResolution, used only by its nanobenchmark); valgrind 3.19 cannot decode
# that instruction. A stub of that one function is preloaded.
printf '#include <cstdint>\nnamespace hwy { namespace platform { std::uint64_t TimerResolution() { return 1; } } }\n' >"$work/stub.cpp"
g++ -shared -fPIC -O2 "$work/stub.cpp" -o "$work/libhwy_timer_stub.so"
echo "| model | instructions (raster stage) | shaded pixels | instructions per pixel |"
echo "|---|---|---|---|"
IFS=, read -ra list <<<"$models"
for m in "${list[@]}"; do
  out=$(LD_PRELOAD="$work/libhwy_timer_stub.so" valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" \
        --toggle-collect='*raster_bands*' "$root/build/pcphong" render "$scene" --size "$size" --threads 1 \
        --model "$m" -o "$work/frame.png" 2>&1)
  ir=$(grep -o 'Collected : [0-9]*' <<<"$out" | grep -o '[0-9]*$')
  px=$(grep -o '[0-9]* pixels shaded' <<<"$out" | grep -o '^[0-9]*')
  awk -v m="$m" -v ir="$ir" -v px="$px" 'BEGIN { printf "| %s | %d | %d | %.1f |\n", m, ir, px, ir / px }'
done
