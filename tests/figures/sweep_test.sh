#!/usr/bin/env bash
# GIVEN figure 9's scenario WHEN swept over 2 Vmax values x 2 seeds THEN the CSV has the four
# runs with their parameters, the same numbers on 1 and 2 threads, the same tau as `uavcov sim`
# of that point, and a valid plot; a range of held-out seeds; bad ranges, keys and seeds get
# exit 2 before anything runs.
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

# Held-out seeds: --seeds FIRST:LAST flies exactly those, each as `uavcov sim --seed S` does.
"$uavcov" sweep "$scenario" --set uav.vmax=1.2,1.6 --set duration=60 --seeds 7:8 -q --no-plots \
  --out "$work/range" >/dev/null || fail "sweep over seeds 7:8 failed"
"$uavcov" sim "$scenario" --set uav.vmax=1.2 --set duration=60 --seed 8 --out "$work/sim8" -q --no-plots >/dev/null
"$py" - "$work/range/sweep.csv" "$work/range/sweep.json" "$work/sim8/report.json" <<'PY' || fail "seeds 7:8 are wrong"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [(r["uav.vmax"], r["seed"]) for r in rows] == [("1.2", "7"), ("1.2", "8"), ("1.6", "7"), ("1.6", "8")], rows
manifest = json.load(open(sys.argv[2]))
assert (manifest["first_seed"], manifest["seeds"]) == (7, 2), manifest
assert abs(float(rows[1]["tau_s"]) - json.load(open(sys.argv[3]))["max_revisit_s"]) < 1e-3
PY

expect_exit 2 "LAST must not be below FIRST" -- "$uavcov" sweep "$scenario" --set uav.vmax=2:1:0.5
expect_exit 2 "three numbers" -- "$uavcov" sweep "$scenario" --set uav.vmax=1:2
expect_exit 2 "nothing to sweep" -- "$uavcov" sweep "$scenario" --set uav.vmax=1
expect_exit 2 "vmx" -- "$uavcov" sweep "$scenario" --set uav.vmx=1,2 --out "$work/bad"
[[ ! -e $work/bad ]] || fail "a rejected sweep left an output folder"
expect_exit 2 "LAST must not be below FIRST" -- "$uavcov" sweep "$scenario" --set uav.vmax=1,2 --seeds 5:3
expect_exit 2 "the sweep sets each run's seed" -- "$uavcov" sweep "$scenario" --set uav.vmax=1,2 --set seed=4
expect_exit 2 "the figure flies seeds 1..N" -- "$uavcov" figure 9 --set seed=4 --out "$work/bad"
[[ ! -e $work/bad ]] || fail "a rejected figure left an output folder"
echo "sweep test passed"
