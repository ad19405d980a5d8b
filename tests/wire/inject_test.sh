#!/usr/bin/env bash
# Malformed samples on every per-tick topic during a real-time mission: every receiver drops
# and counts them, and the mission still completes with a sane report. Run in tools/isolated.
#   inject_test.sh BIN_DIR PROJECT_SOURCE_DIR
set -uo pipefail
bin=$(readlink -f "$1"); src=$(readlink -f "$2")
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-inject.XXXXXX")
set -m
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
cleanup() {
  [[ -n ${run:-} ]] && kill -TERM -- "-$run" 2>/dev/null
  ((failures > 0)) && { echo "---- run.log" >&2; tail -n 40 "$dir/run.log" >&2; cat "$dir/inject.log" >&2; }
  rm -rf "$dir"
}
trap cleanup EXIT
json() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print($2)" "$1"; }

"$bin/uavcov" run "$src/scenarios/fig9.yaml" --mode realtime --rate 10 --set duration=60 \
  --out "$dir/report" --no-plots >"$dir/run.log" 2>&1 &
run=$!
timeout 60 grep -q -m1 "\[world\]: flying" <(tail -n +1 -F "$dir/run.log" 2>/dev/null) || fail "the mission did not start"
timeout 60 "$bin/uavcov-inject" --seconds 3 >"$dir/inject.log" 2>&1 || fail "the injector failed"
timeout 120 tail --pid="$run" -f /dev/null || fail "the mission did not end"
wait "$run" || fail "uavcov run exited with $?"
unset run

report=$dir/report/report.json
[[ -f $report ]] || { fail "no report"; exit 1; }
for topic in clock target_truth team_belief uav_state; do
  n=$(json "$report" "r['topics']['$topic']['dropped_malformed']")
  ((n > 0)) || fail "the monitor dropped no malformed $topic sample"
done
world=$(grep -o "[0-9]* states dropped (malformed or implausible)" "$dir/run.log" | awk '{print $1}')
((${world:-0} > 0)) || fail "the world dropped no malformed state: $(grep '\[world\]:' "$dir/run.log" | tail -1)"
for uav in 1 2; do
  grep -Eq "^\[uav $uav\] \[WARN\] \[[0-9.]+\] \[uav $uav\]: dropped a malformed clock sample" "$dir/run.log" ||
    fail "UAV $uav dropped no malformed clock sample"
done
grep -Eq "^\[uav 1\] \[WARN\] \[[0-9.]+\] \[uav 1\]: dropped a malformed UAV state" "$dir/run.log" ||
  fail "UAV 1 dropped no malformed teammate state"
[[ $(json "$report" "all(t['visits'] > 0 for t in r['targets']) and 0 < r['max_revisit_s'] < 60") == True ]] ||
  fail "the report is not sane: tau $(json "$report" "r['max_revisit_s']")"
((failures == 0)) && echo "ok: malformed samples dropped and counted by world ($world), UAVs and monitor; mission completed"
exit $((failures > 0))
