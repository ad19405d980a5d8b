#!/usr/bin/env bash
# The loss curves of docs/reliability.md: tau against the link model's independent loss, burst
# length and radio range (docs/scenario.md "comm") on figure 9 and team4, SEEDS seeds a point,
# as box plots, and the table of median tau at 10, 30 and 50 % loss over the lossless median.
#   tools/sweep/loss_curves.sh BIN_DIR OUT_DIR [SEEDS [--set key=value ...]]
# SEEDS is uavcov sweep's --seeds: N (seeds 1 … N, default 20) or FIRST:LAST (held-out seeds).
# Extra --set arguments go to every sweep (comm.dead_reckoning=false and comm.max_age=1e9 give
# the paper's rules on lossy links: the last state heard, used as it is, however old).
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: $0 BIN_DIR OUT_DIR [SEEDS [--set key=value ...]]" >&2; exit 2; }
bin=$(readlink -f "$1")
out=$2
seeds=${3:-20}
shift $(($# >= 3 ? 3 : 2))
extra=("$@")
src=$(dirname "$(readlink -f "$0")")/../..
mkdir -p "$out"
# The interpreter and the script uavcov itself draws with (docs/figures.md): Debian's python3
# has matplotlib where a python3 earlier on the PATH may not, and the script lives in
# share/uavcov/plot beside bin/ (bin/plot/ was an old build's copy).
python=${UAVCOV_PYTHON:-/usr/bin/python3}
plot=${UAVCOV_PLOT_SCRIPT:-$bin/../share/uavcov/plot/uavcov_plot.py}
[[ -f $plot ]] || { echo "$0: no plot script at $plot (set UAVCOV_PLOT_SCRIPT)" >&2; exit 2; }

sweep() {  # sweep NAME SCENARIO --set ...
  local name=$1 scenario=$2; shift 2
  "$bin/uavcov" sweep "$src/scenarios/$scenario.yaml" "$@" "${extra[@]}" --seeds "$seeds" \
    --out "$out/$name" --no-plots -q >/dev/null
}

for scenario in fig9 team4; do
  sweep "$scenario-loss" "$scenario" --set comm.loss=0:0.9:0.1
  # Bursts at a fixed 30 % long-run loss: only their length changes.
  sweep "$scenario-burst" "$scenario" --set comm.burst.bad_fraction=0.3 \
    --set comm.burst.mean_length=1,2,4,8,16,32,64
  sweep "$scenario-range" "$scenario" --set comm.range.kind=disk \
    --set comm.range.radius=10,20,30,40,60,80,120,160,220
done

# Every panel's dashed line is the lossless median (p = 0 of the loss sweep).
lossless() {
  "$python" -c 'import csv, statistics, sys
print(statistics.median(float(r["tau_s"]) for r in csv.DictReader(open(sys.argv[1]))
                        if not r["error"] and float(r["comm.loss"]) == 0))' "$out/$1-loss/sweep.csv"
}
refs=(--reference "$(lossless fig9)" --reference "$(lossless team4)")
for what in loss burst range; do
  "$python" "$plot" boxes --out "$out/$what" --label "figure 9 (2 UAVs)" --label "team4 (4 UAVs)" \
    "${refs[@]}" "$out/fig9-$what/sweep.csv" "$out/team4-$what/sweep.csv"
done

# The ratio tables: median tau at p = 0.1, 0.3, 0.5 over the median at p = 0 (the lossless
# median); then the same ratio at every burst length and every radio range. Also in OUT/ratios.md.
"$python" - "$out" <<'PY' | tee "$out/ratios.md"
import csv, statistics, sys
out = sys.argv[1]

def medians(scenario, what, key):
    taus = {}
    for row in csv.DictReader(open(f"{out}/{scenario}-{what}/sweep.csv")):
        if not row["error"]:
            taus.setdefault(round(float(row[key]), 2), []).append(float(row["tau_s"]))
    return {x: statistics.median(t) for x, t in sorted(taus.items())}

lossless = {}
print("| scenario | median τ at 0 % (s) | 10 % | 30 % | 50 % |")
print("| --- | ---: | ---: | ---: | ---: |")
for scenario in ("fig9", "team4"):
    m = medians(scenario, "loss", "comm.loss")
    lossless[scenario] = m[0.0]
    cells = " | ".join(f"{m[p] / m[0.0]:.2f}" for p in (0.1, 0.3, 0.5))
    print(f"| {scenario} | {m[0.0]:.1f} | {cells} |")
for what, key, head in (("burst", "comm.burst.mean_length", "mean burst length (ticks), 30 % loss"),
                        ("range", "comm.range.radius", "disk radius (m)")):
    print()
    rows = {s: medians(s, what, key) for s in ("fig9", "team4")}
    xs = list(rows["fig9"])
    print(f"| {head}: median τ / lossless | " + " | ".join(f"{x:g}" for x in xs) + " |")
    print("| --- |" + " ---: |" * len(xs))
    for s, m in rows.items():
        print(f"| {s} | " + " | ".join(f"{m[x] / lossless[s]:.2f}" for x in xs) + " |")
PY
