#!/usr/bin/env bash
# What a plug-in author does: install pcphong into a prefix, build the minimal plug-in against the
# installed package from outside the source tree (find_package(pcphong) -> pcphong::plugin, and
# pkg-config), and run the installed CLI's compare with it (it must fail: exit code 2). Then the
# Debian package: cpack -G DEB, its files and its dependencies.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1") source=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
for f in bin/pcphong include/pcphong/renderer_plugin.h share/pcphong/shaders/phong.frag share/pcphong/shaders/phong.vert \
         share/cmake/pcphong/pcphongConfig.cmake share/pkgconfig/pcphong.pc; do
  [ -e "$prefix/$f" ] || { echo "FAIL: not installed: $f"; exit 1; }
done
ls "$prefix"/lib*/pcphong/plugins/flat_colour.so "$prefix"/lib*/pcphong/plugins/affine.so > /dev/null
# man pcphong: generated from the CLI's help, every subcommand's help and examples in it.
page="$prefix/share/man/man1/pcphong.1"
[ -s "$page" ] || { echo "FAIL: not installed: share/man/man1/pcphong.1"; exit 1; }
for sub in scenes info render reference compare error-table trade stability conform merge bench scaling; do
  grep -q "^\.SS $sub\$" "$page" || { echo "FAIL: the man page has no section for $sub"; exit 1; }
done
grep -q "pcphong compare builtin --model exact" "$page" || { echo "FAIL: the man page lacks compare's examples"; exit 1; }

# The example, copied out of the source tree, against the installed package only.
cp -r "$prefix"/share/doc/pcphong/examples/flat_colour "$tmp/author"
cmake -S "$tmp/author" -B "$tmp/author/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$tmp/configure.log"
cmake --build "$tmp/author/build" > "$tmp/build.log"
# The same with pkg-config and a bare compiler call.
cflags=$(PKG_CONFIG_PATH="$prefix/share/pkgconfig" pkg-config --cflags pcphong)
include=$(echo $cflags | sed 's/^-I//')
[ "$(realpath "$include")" = "$prefix/include" ] || { echo "FAIL: pkg-config --cflags pcphong gave '$cflags'"; exit 1; }
cc -shared -fPIC -fvisibility=hidden $cflags "$tmp/author/flat_colour_plugin.c" -lm -o "$tmp/flat_pkgconfig.so"

for so in "$tmp/author/build/flat_colour.so" "$tmp/flat_pkgconfig.so"; do
  set +e
  "$prefix/bin/pcphong" compare spheres --renderer "$so" --size 160x120 > "$tmp/compare.log" 2>&1
  rc=$?
  set -e
  [ $rc -eq 2 ] || { echo "FAIL: compare with $so exited $rc, not 2"; cat "$tmp/compare.log"; exit 1; }
  grep -q "flat-colour vs smooth" "$tmp/compare.log"
done

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/deb" > "$tmp/cpack.log"
deb=$(ls "$tmp"/deb/pcphong_*.deb)
dpkg-deb -c "$deb" > "$tmp/contents"
for f in ./usr/bin/pcphong ./usr/include/pcphong/renderer_plugin.h ./usr/share/cmake/pcphong/pcphongConfig.cmake \
         ./usr/share/pkgconfig/pcphong.pc ./usr/share/man/man1/pcphong.1; do
  grep -q " $f\$" "$tmp/contents" || { echo "FAIL: $deb lacks $f"; exit 1; }
done
depends=$(dpkg-deb -f "$deb" Depends)
for d in libegl-mesa0 libpng16-16 libhwy1; do
  case "$depends" in *"$d"*) ;; *) echo "FAIL: $deb does not depend on $d: $depends"; exit 1 ;; esac
done
echo "installed, built a plug-in against the package (CMake and pkg-config), compare failed it; $(basename "$deb"): $depends"
