#!/usr/bin/env bash
# The harness survives what it tests (docs/runner.md): plug-ins that crash, hang, leak, return a
# frame of the wrong size or flake, run by conform over the built-in cases in workers; the
# baselines, retries, resume after SIGKILL and SIGINT, and diff-runs.
# Usage: isolation_test.sh PCPHONG PLUGIN_DIR
set -uo pipefail
pcphong=$1 plugins=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
fail() { echo "FAIL: $*"; failed=1; }
small=(--size 64x48 --skip trade,stability,error-table)
# The cases of `conform builtin`: each scene of the set at its default view and its camera.
cases=$(( 2 * $("$pcphong" scenes list | grep -vc "not in 'builtin'") ))
misbehaving=$(( cases / 3 ))  # every third render: cases 2, 5, 8, ...

# expect CODE COMMAND...: runs it and checks the exit code (stdout in $tmp/out, stderr in $tmp/err).
expect() {
  local code=$1; shift
  "$@" > "$tmp/out" 2> "$tmp/err"
  local rc=$?
  [ "$rc" -eq "$code" ] || { fail "exit $rc, not $code: $*"; tail -n 5 "$tmp/out" "$tmp/err"; }
}

# statuses DIR: "index:status" of each case in DIR/results.json, in order.
statuses() { python3 -c 'import json,sys; print(" ".join("%d:%s" % (c["index"], c["status"]) for c in json.load(open(sys.argv[1]))["cases"]))' "$1/results.json"; }

# The third render of each worker misbehaves: cases 2, 5, 8, ... (from 0) have the status, the
# others pass with their images in place, and the run's exit code is the status's.
# The hog touches its 512 MiB in about 1.3 s here (a page fault is about 10 us on this VM): its
# timeout leaves it room under load; the hang's is short, since it is waited out four times.
for spec in segv_third:crash:6:60 hang:timeout:7:2 hog:resource:8:60; do
  IFS=: read -r kind status code timeout <<< "$spec"
  expect "$code" "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=$kind "${small[@]}" \
    --timeout "$timeout" --memory-limit 512M --out "$tmp/$kind"
  want=""
  for i in $(seq 0 $((cases - 1))); do
    if [ $((i % 3)) -eq 2 ]; then want+="$i:$status "; else want+="$i:pass "; fi
  done
  [ "$(statuses "$tmp/$kind")" = "${want% }" ] || fail "$kind: statuses $(statuses "$tmp/$kind"), not ${want% }"
  n=$(find "$tmp/$kind/report/cases" -name cpu.png | wc -l)
  [ "$n" -eq $((cases - misbehaving)) ] || fail "$kind: $n cases with images, not the $((cases - misbehaving)) that passed"
  [ -s "$tmp/$kind/junit.xml" ] || fail "$kind: no junit.xml"
done
grep -q "SIGSEGV" "$tmp/segv_third/results.json" || fail "the crash does not name its signal"
grep -q "segv_third: writing through a null pointer" "$tmp/segv_third/results.json" || fail "the crash lacks the worker's last output"
grep -q "within --timeout 2 s" "$tmp/hang/results.json" || fail "the timeout does not say so"
grep -q "under --memory-limit 512 MiB" "$tmp/hog/results.json" || fail "the resource status does not name the limit"

expect 4 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=wrong_size "${small[@]}" --out "$tmp/wrong_size"
[ "$(statuses "$tmp/wrong_size" | tr ' ' '\n' | grep -c ':error$')" -eq "$cases" ] || fail "wrong_size: not $cases errors"
grep -q "bad frame: 32x48 for a 64x48 view" "$tmp/wrong_size/results.json" || fail "wrong_size: the error is not named"

# Baselines: the failures.csv a run writes makes the same run green; a changed expectation makes
# it red for that case; a stale one is unexpected-pass; a duplicate line is a usage error.
expect 0 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=segv_third "${small[@]}" \
  --expectations "$tmp/segv_third/failures.csv" --out "$tmp/expected"
[ "$(statuses "$tmp/expected" | tr ' ' '\n' | grep -c ':expected-fail$')" -eq "$misbehaving" ] || fail "expectations: not $misbehaving expected-fail"
sed 's/^horizon@default,misbehaving,crash$/horizon@default,misbehaving,fail/' "$tmp/segv_third/failures.csv" > "$tmp/changed.csv"
expect 6 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=segv_third "${small[@]}" \
  --expectations "$tmp/changed.csv" --out "$tmp/changed"
grep -q "^  crash  *horizon@default,misbehaving" "$tmp/out" || fail "changed expectation: horizon@default is not the unexpected crash"
{ cat "$tmp/segv_third/failures.csv"; echo "corridor@default,misbehaving,fail"; } > "$tmp/stale.csv"
expect 9 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=segv_third "${small[@]}" \
  --expectations "$tmp/stale.csv" --out "$tmp/stale"
statuses "$tmp/stale" | grep -q "0:unexpected-pass" || fail "stale expectation: not unexpected-pass"
{ cat "$tmp/segv_third/failures.csv"; tail -1 "$tmp/segv_third/failures.csv"; } > "$tmp/duplicate.csv"
expect 5 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=segv_third "${small[@]}" \
  --expectations "$tmp/duplicate.csv" --out "$tmp/duplicate"
grep -q "is given twice" "$tmp/err" || fail "a duplicate expectation is not named: $(cat "$tmp/err")"
printf '^corridor@\n# a comment\ntiny@cam0,misbehaving$\n' > "$tmp/skips.txt"
expect 6 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=segv_third "${small[@]}" --skips "$tmp/skips.txt" --out "$tmp/skipped"
[ "$(statuses "$tmp/skipped" | tr ' ' '\n' | grep -c ':skip$')" -eq 3 ] || fail "skips: not 3 skipped: $(statuses "$tmp/skipped")"

# Flakes: the flaky renderer fails every second render in a worker; retried in a fresh one it passes.
expect 2 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=flaky "${small[@]}" --out "$tmp/flaky"
statuses "$tmp/flaky" | grep -q "1:fail" || fail "flaky without retries: case 1 is not fail"
expect 0 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=flaky "${small[@]}" --retry-unexpected 2 --out "$tmp/flaky2"
statuses "$tmp/flaky2" | grep -q "1:flake" || fail "flaky with --retry-unexpected 2: case 1 is not flake: $(statuses "$tmp/flaky2")"
python3 -c 'import json,sys; c=json.load(open(sys.argv[1]))["cases"][1]; assert c["first_status"]=="fail" and c["tries"][0]["status"]=="pass", c' \
  "$tmp/flaky2/results.json" || fail "the flake's tries are not kept"
echo 'misbehaving$' > "$tmp/flakes.txt"
expect 0 "$pcphong" conform builtin --renderer "$plugins/misbehaving.so" --renderer-option misbehave=flaky "${small[@]}" --flakes "$tmp/flakes.txt" --out "$tmp/known"
statuses "$tmp/known" | grep -q "1:known-flake" || fail "--flakes: case 1 is not known-flake"

# Resume: killed at three points, then resumed, the results equal an uninterrupted run's, timings
# (case_seconds, JUnit times) and the command line aside.
norm() {
  python3 - "$1" <<'EOF'
import json, re, sys
d = sys.argv[1]
r = json.load(open(d + "/results.json"))
for c in r["cases"]: c.pop("case_seconds", None)
r["provenance"].pop("command line"); r["provenance"].pop("date")
junit = re.sub(r' time="[^"]*"', "", open(d + "/junit.xml").read())
data = re.sub(r'"case_seconds": ?[0-9.e+-]+,?', "", open(d + "/report/data.js").read())
data = re.sub(r'"(command line|date)": ?"[^"]*",?', "", data)
print(json.dumps(r, sort_keys=True)); print(junit); print(data)
EOF
}
builtin_run=(conform builtin --models plane,exact,affine "${small[@]}")
expect 0 "$pcphong" "${builtin_run[@]}" --out "$tmp/whole"
norm "$tmp/whole" > "$tmp/whole.norm"
for at in 2 13 30; do
  "$pcphong" "${builtin_run[@]}" --out "$tmp/kill$at" > /dev/null 2>&1 &
  pid=$!
  while kill -0 $pid 2> /dev/null && [ "$(cat "$tmp/kill$at/journal.jsonl" 2> /dev/null | wc -l)" -lt $((at + 1)) ]; do sleep 0.01; done
  kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null
  [ ! -e "$tmp/kill$at/results.json" ] || fail "killed at $at: the run finished before the kill"
  expect 0 "$pcphong" conform --resume "$tmp/kill$at"
  grep -q "conform: resuming" "$tmp/out" || fail "resume at $at does not say what it found"
  norm "$tmp/kill$at" > "$tmp/kill$at.norm"
  cmp -s "$tmp/whole.norm" "$tmp/kill$at.norm" || { fail "killed at $at and resumed: results differ"; diff "$tmp/whole.norm" "$tmp/kill$at.norm" | head -5; }
done
"$pcphong" "${builtin_run[@]}" --out "$tmp/int" > "$tmp/int.out" 2>&1 &
pid=$!
while kill -0 $pid 2> /dev/null && [ "$(cat "$tmp/int/journal.jsonl" 2> /dev/null | wc -l)" -lt 6 ]; do sleep 0.01; done
kill -INT $pid; wait $pid; rc=$?
[ $rc -eq 130 ] || fail "SIGINT: exit $rc, not 130"
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["interrupted"]["done"] < 36 and r["verdict_line"].startswith("INTERRUPTED")' \
  "$tmp/int/results.json" || fail "SIGINT: results.json does not say it was interrupted"
expect 0 "$pcphong" conform --resume "$tmp/int"
norm "$tmp/int" > "$tmp/int.norm"
cmp -s "$tmp/whole.norm" "$tmp/int.norm" || fail "interrupted and resumed: results differ"
expect 5 "$pcphong" conform --resume "$tmp/int" --models exact
grep -q "give it alone" "$tmp/err" || fail "--resume with other options is not refused"

# diff-runs: a run that spoils horizon against one that spoils corridor: one regression, one fix.
for s in horizon corridor; do
  expect 2 "$pcphong" conform corridor horizon --camera default --renderer "$plugins/misbehaving.so" \
    --renderer-option spoil=$s "${small[@]}" --out "$tmp/spoil-$s"
done
expect 2 "$pcphong" diff-runs "$tmp/spoil-horizon" "$tmp/spoil-corridor"
grep -q "^diff-runs: 1 regression, 1 fix, 0 status changes, 0 error changes, 0 new, 0 gone$" "$tmp/out" ||
  fail "diff-runs: $(cat "$tmp/out")"
grep -q "^regression  *corridor  *misbehaving  *pass  *fail" "$tmp/out" || fail "diff-runs: the regression is not corridor's"
grep -q "^fix  *horizon  *misbehaving  *fail  *pass" "$tmp/out" || fail "diff-runs: the fix is not horizon's"
grep -q 'href="../../spoil-horizon/report/index.html#case=' "$tmp/spoil-corridor/report/diff-runs.html" ||
  fail "diff-runs: the page does not link the old run's cases"
expect 0 "$pcphong" diff-runs "$tmp/spoil-corridor" "$tmp/spoil-corridor"

# The built-in renderers isolated too, and a plug-in in-process with --no-isolate.
expect 0 "$pcphong" conform corridor --camera default --models exact --isolate "${small[@]}" --out "$tmp/isolated"
expect 0 "$pcphong" conform corridor --camera default --renderer "$plugins/misbehaving.so" --no-isolate "${small[@]}" --out "$tmp/inprocess"
exit $failed
