#!/usr/bin/env bash
# GIVEN figure 9's scenario WHEN swept over 2 Vmax values x 2 seeds THEN the CSV has the four
# runs with their parameters, the same numbers on 1 and 2 threads, the same tau as `uavcov sim`
# of that point, and a valid plot; bad ranges and keys get exit 2 before anything runs.
source "$(dirname "$0")/common.sh"

scenario=$src/scenarios/fig9.yaml
sweep() { "$uavcov" sweep "$scenario" --set uav.vmax=0.8:1.2:0.4 --set duration=60 --seeds 2 -q "$@"; }
sweep --jobs 2 --out "$work/two" >"$work/two.txt" || fail "sweep failed: $(cat "$work/two.txt")"
sweep --jobs 1 --out "$work/one" --no-plots >/dev/null || fail "sweep on one thread failed"
check_images "$work/two/sweep.png" "$work/two/sweep.svg"
cmp "$work/one/sweep.csv" "$work/two/sweep.csv" || fail "1 and 2 threads give different CSVs"

"$uavcov" sim "$scenario" --set uav.vmax=1.2 --set duration=60 --seed 2 --out "$work/sim" -q --no-plots >/dev/null
"$py" - "$work/two/sweep.csv" "$work/sim/report.json" <<'PY' || fail "sweep.csv is wrong"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
points = [(r["uav.vmax"], r["seed"]) for r in rows]
assert points == [("0.8", "1"), ("0.8", "2"), ("1.2", "1"), ("1.2", "2")], points
for r in rows:
    assert r["error"] == "", r
    assert 0 < float(r["tau_s"]) <= 60, r
    assert int(r["visits"]) > 0 and float(r["distance_m"]) > 0, r
    taus = [float(v) for k, v in r.items() if k.startswith("tau_target_")]
    assert len(taus) == 5 and abs(max(taus) - float(r["tau_s"])) < 1e-3, r
sim = json.load(open(sys.argv[2]))
assert abs(float(rows[3]["tau_s"]) - sim["max_revisit_s"]) < 1e-3, (rows[3], sim["max_revisit_s"])
print("sweep.csv:", len(rows), "rows, matching uavcov sim")
PY
grep -q "4 runs" "$work/two.txt" || fail "no run count in the summary: $(cat "$work/two.txt")"

expect_exit 2 "LAST must not be below FIRST" -- "$uavcov" sweep "$scenario" --set uav.vmax=2:1:0.5
expect_exit 2 "three numbers" -- "$uavcov" sweep "$scenario" --set uav.vmax=1:2
expect_exit 2 "nothing to sweep" -- "$uavcov" sweep "$scenario" --set uav.vmax=1
expect_exit 2 "vmx" -- "$uavcov" sweep "$scenario" --set uav.vmx=1,2 --out "$work/bad"
[[ ! -e $work/bad ]] || fail "a rejected sweep left an output folder"
echo "sweep test passed"
