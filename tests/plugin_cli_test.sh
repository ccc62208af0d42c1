#!/usr/bin/env bash
# --renderer PATH.so from the command line: bad plug-ins are one line on stderr, exit code 4 and no
# output file; the minimal example fails compare (exit 2); the affine example passes against Mesa
# noperspective with the built-in affine's verdicts, and runs in render, trade, bench and conform.
# Usage: plugin_cli_test.sh PCPHONG PLUGIN_DIR EXAMPLE_DIR
set -uo pipefail
pcphong=$1 plugins=$2 examples=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
fail() { echo "FAIL: $*"; failed=1; }

# expect CODE COMMAND...: runs it, checks the exit code; stderr is left in $tmp/err.
expect() {
  local code=$1; shift
  "$@" > "$tmp/out" 2> "$tmp/err"
  local rc=$?
  [ "$rc" -eq "$code" ] || { fail "exit $rc, not $code: $*"; cat "$tmp/out" "$tmp/err"; }
}

for bad in abi no_entry create render size nan depth name; do
  so="$plugins/bad_$bad.so"
  expect 4 "$pcphong" render spheres --renderer "$so" --size 64x48 -o "$tmp/$bad.png"
  [ "$(wc -l < "$tmp/err")" -eq 1 ] || fail "$bad: stderr is not one line: $(cat "$tmp/err")"
  grep -q "^pcphong: $so: " "$tmp/err" || fail "$bad: the message does not name the file: $(cat "$tmp/err")"
  [ ! -e "$tmp/$bad.png" ] || fail "$bad: render left an output file"
done
# compare draws Mesa first, then the plug-in: the bad frame still leaves no results behind.
expect 4 "$pcphong" compare spheres --renderer "$plugins/bad_nan.so" --size 64x48 --out "$tmp/compare-nan"
[ ! -e "$tmp/compare-nan/results.json" ] || fail "compare wrote results.json for a bad plug-in"
expect 4 "$pcphong" render spheres --renderer ./no-such-plugin.so -o "$tmp/x.png"
grep -q "no such plug-in file" "$tmp/err" || fail "a missing plug-in file is not named: $(cat "$tmp/err")"

expect 2 "$pcphong" compare spheres --renderer "$examples/flat_colour.so" --size 160x120
grep -q "flat-colour vs smooth" "$tmp/out" || fail "compare does not name the plug-in: $(cat "$tmp/out")"
# The affine plug-in's verdicts are the built-in affine's, line for line, both judged against the
# bound it records (as the built-in affine is on the textured scenes anyway).
"$pcphong" compare builtin --model affine --bounds --size 160x120 > "$tmp/builtin-affine.txt"
"$pcphong" compare builtin --renderer "$examples/affine.so" --against noperspective --bounds --size 160x120 > "$tmp/plugin-affine.txt"
diff "$tmp/builtin-affine.txt" "$tmp/plugin-affine.txt" || fail "the affine plug-in's compare differs from the built-in affine's"
expect 0 "$pcphong" render corridor --renderer "$examples/affine.so" -o "$tmp/affine.png"
grep -q "corridor: affine affine in" "$tmp/out" || fail "render does not name the plug-in: $(cat "$tmp/out")"
expect 4 "$pcphong" render corridor --renderer "$examples/affine.so" --renderer-option model=exact -o "$tmp/y.png"
grep -q "it takes no model=exact" "$tmp/err" || fail "the affine plug-in took a model: $(cat "$tmp/err")"
expect 0 "$pcphong" trade corridor --renderer "$examples/affine.so" --size 160x120 --repeat 1 --out "$tmp/trade"
grep -q '"model": "affine"' "$tmp/trade/trade.json" || fail "trade has no affine row"
expect 0 "$pcphong" bench corridor --renderer "$examples/affine.so" --size 160x120 --threads 1 --repeat 1 --json "$tmp/bench.json"
grep -q '"renderer": "affine"' "$tmp/bench.json" || fail "bench has no plug-in row"
# conform judges a plug-in as exact is judged, against smooth: affine fails corridor (exit 2), and
# the report still names it.
expect 2 "$pcphong" conform corridor --renderer "$examples/affine.so" --size 160x120 --repeat 1 --out "$tmp/conform"
grep -q '"model": "affine"' "$tmp/conform/results.json" || fail "conform's results do not name the plug-in"
exit $failed
