#!/usr/bin/env bash
# GIVEN a fresh build WHEN `uavcov figure 6` runs with 2 seeds of 60 s THEN it writes the
# figure as valid PNG and SVG, the page, the tau table and a report folder per seed, with
# taus that match the runs' own reports; bad input gets exit 2 and one clear message.
source "$(dirname "$0")/common.sh"

out=$work/fig6
"$uavcov" figure 6 --seeds 2 --duration 60 --out "$out" -q >"$work/stdout" \
  || fail "uavcov figure 6 failed: $(cat "$work/stdout")"
for f in figure6.png figure6.svg report.html tau.csv; do
  [[ -s $out/$f ]] || fail "missing $out/$f"
done
for s in 01 02; do
  for f in report.json report.html gaps.csv trajectories.csv; do
    [[ -s $out/runs/seed-$s/$f ]] || fail "missing $out/runs/seed-$s/$f"
  done
done
check_images "$out/figure6.png" "$out/figure6.svg"

# tau.csv: a row per seed, and each tau equals what that run's report.json says.
"$py" - "$out" <<'PY' || fail "tau.csv does not match the runs"
import csv, json, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/tau.csv")))
assert [r["seed"] for r in rows] == ["1", "2"], rows
for r in rows:
    report = json.load(open(f"{out}/runs/seed-0{r['seed']}/report.json"))
    assert report["duration_s"] == 60, report["duration_s"]
    assert abs(float(r["tau_s"]) - report["max_revisit_s"]) < 1e-3, (r, report["max_revisit_s"])
    assert 0 < float(r["tau_s"]) <= 60, r
print("tau.csv matches", len(rows), "runs")
PY
grep -q "tau median" "$work/stdout" || fail "no tau summary on stdout"

# A figure whose scenario is not there (figures 10 and 11 before their scenarios exist).
mkdir "$work/empty"
expect_exit 2 "fig10.yaml does not exist" -- "$uavcov" figure 10 --scenarios "$work/empty" --out "$work/x"
[[ ! -e $work/x ]] || fail "a failed figure left an output folder"
expect_exit 2 "from 6 to 12" -- "$uavcov" figure 5
expect_exit 2 "--duration must be a finite number in (0, inf)" -- "$uavcov" figure 6 --duration 0
expect_exit 2 "seeds" -- "$uavcov" figure 6 --seeds 0
echo "figure test passed"
