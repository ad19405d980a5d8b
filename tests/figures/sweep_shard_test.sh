#!/usr/bin/env bash
# GIVEN a sweep of figure 9 (3 Vmax x 2 Umax values x 2 seeds = 12 runs) WHEN it runs whole, and
# again as 5 shards (12 is no multiple of 5: shards of 3 and 2 runs) merged in a shuffled order
# THEN the merged sweep.csv is the whole sweep's byte for byte, and so are its plot and its
# table; the summary and sweep.json give missions per second; a shard missing, given twice or
# from another sweep is refused with exit 2 and nothing written.
source "$(dirname "$0")/common.sh"

scenario=$src/scenarios/fig9.yaml
sweep() {
  "$uavcov" sweep "$scenario" --set uav.vmax=0.8:1.2:0.2 --set uav.umax=0.2,0.3 --set duration=60 \
    --seeds 2 -q "$@"
}
sweep --out "$work/whole" >"$work/whole.txt" || fail "whole sweep failed: $(cat "$work/whole.txt")"
for i in 1 2 3 4 5; do
  sweep --shard "$i/5" --jobs 1 --out "$work/s$i" >"$work/s$i.txt" || fail "shard $i failed: $(cat "$work/s$i.txt")"
  [[ ! -e $work/s$i/sweep.png ]] || fail "shard $i drew a plot of part of the grid"
done
grep -q "(shard 2/5 of 12)" "$work/s2.txt" || fail "shard summary: $(cat "$work/s2.txt")"
"$uavcov" sweep merge "$work/s4" "$work/s1" "$work/s5" "$work/s3" "$work/s2" --out "$work/merged" \
  >"$work/merged.txt" || fail "merge failed: $(cat "$work/merged.txt")"

cmp "$work/whole/sweep.csv" "$work/merged/sweep.csv" || fail "merged CSV differs from the whole sweep's"
cmp "$work/whole/sweep.svg" "$work/merged/sweep.svg" || fail "merged SVG differs from the whole sweep's"
cmp "$work/whole/sweep.png" "$work/merged/sweep.png" || fail "merged PNG differs from the whole sweep's"
# The table of tau per combination: the lines before the run count, identical.
diff <(grep -v "runs in\|runs from\|shard\|plot:" "$work/whole.txt") \
     <(grep -v "runs in\|runs from\|shard\|plot:" "$work/merged.txt") || fail "the tables differ"

grep -Eq "12 runs in [0-9.]+ s on [0-9]+ threads?, [0-9.]+ missions/s" "$work/whole.txt" \
  || fail "no missions/s in the summary: $(cat "$work/whole.txt")"
"$py" - "$work" <<'PY' || fail "sweep.json is wrong"
import json, sys
work = sys.argv[1]
whole = json.load(open(f"{work}/whole/sweep.json"))
assert whole["grid_runs"] == 12 and whole["shard"] == {"index": 1, "count": 1}, whole
[t] = whole["timings"]
assert t["runs"] == 12 and t["wall_s"] > 0, t
assert abs(t["missions_per_s"] - 12 / t["wall_s"]) < 1e-6 * t["missions_per_s"], t
s3 = json.load(open(f"{work}/s3/sweep.json"))
assert s3["shard"] == {"index": 3, "count": 5} and s3["timings"][0]["runs"] == 2, s3
merged = json.load(open(f"{work}/merged/sweep.json"))
assert [t["shard"] for t in merged["timings"]] == [1, 2, 3, 4, 5], merged["timings"]
assert sum(t["runs"] for t in merged["timings"]) == 12
assert merged["axes"] == whole["axes"] and merged["scenario_digest"] == whole["scenario_digest"]
print("sweep.json: whole, shard and merged agree")
PY

expect_exit 2 "shard 5/5 is missing" -- "$uavcov" sweep merge "$work/s1" "$work/s2" "$work/s3" "$work/s4" --out "$work/bad1"
expect_exit 2 "given twice" -- "$uavcov" sweep merge "$work/s1" "$work/s2" "$work/s2" "$work/s3" "$work/s4" "$work/s5" --out "$work/bad2"
"$uavcov" sweep "$scenario" --set uav.vmax=0.8:1.2:0.2 --set uav.umax=0.2,0.4 --set duration=60 \
  --seeds 2 -q --shard 5/5 --out "$work/other" >/dev/null || fail "the other sweep's shard failed"
expect_exit 2 "not a shard of the same sweep" -- "$uavcov" sweep merge "$work/s1" "$work/s2" "$work/s3" "$work/s4" "$work/other" --out "$work/bad3"
expect_exit 2 "I must be from 1 to N" -- "$uavcov" sweep "$scenario" --set uav.vmax=1,2 --shard 0/3
expect_exit 2 "expected I/N" -- "$uavcov" sweep "$scenario" --set uav.vmax=1,2 --shard 2
for b in bad1 bad2 bad3; do [[ ! -e $work/$b ]] || fail "a refused merge wrote $b"; done
echo "sweep shard test passed"
