#!/bin/sh
# Writes the man page pcphong(1) from the CLI's own help at build time (CMakeLists.txt, target
# manpage): help2man reads `pcphong --help` and `--version`, and each subcommand's `--help`,
# examples included, becomes a subsection of SUBCOMMANDS, so the page cannot drift from the CLI.
#   cmake/manpage.sh PCPHONG_EXECUTABLE OUTPUT.1
set -eu
exe=$1
out=$2
include=$(mktemp)
trap 'rm -f "$include" "$out.tmp"' EXIT
# roff: a backslash doubled, a line that starts with . or ' escaped.
roff() { sed -e 's/\\/\\\\/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }
{
  echo "[SUBCOMMANDS]"
  for sub in $("$exe" --help | sed -n '/^Subcommands:/,/^$/p' | awk 'NR > 1 && NF { print $1 }'); do
    echo ".SS $sub"
    echo ".nf"
    "$exe" "$sub" --help | roff
    echo ".fi"
  done
  cat <<'ROFF'
[EXIT STATUS]
.TP
0
pass
.TP
1
warning
.TP
2
failure
.TP
3
image size mismatch
.TP
4
file, scene, GL or plug-in error
.TP
5
usage error (the message names the option)
.PP
The project's ./run and ./test exit with 10 when their set-up (packages, configure, build) fails.
[FILES]
.TP
DIR/results.json, DIR/junit.xml, DIR/report/index.html
what conform writes with \-\-out DIR
[SEE ALSO]
The README and docs/ of the source tree, and /usr/share/doc/pcphong/examples/ for plug-in authors.
ROFF
} > "$include"
help2man --no-info --no-discard-stderr \
  --name "perspective-correct Phong shading, a CPU rasterizer checked pixel by pixel against Mesa OpenGL" \
  --include "$include" --output "$out.tmp" "$exe"
mv "$out.tmp" "$out"
