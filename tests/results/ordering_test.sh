#!/usr/bin/env bash
# The paper's ordering of its section 5 results, over seeds 1-10 (median tau):
# coverage path (fig7) > Algorithm 1 (fig6) > Algorithm 2 (fig8) > Algorithm 3 (fig9),
# each within the paper's range (docs/results.md has the numbers and why they differ).
#   ordering_test.sh BIN_DIR PROJECT_SOURCE_DIR
set -euo pipefail
bin=$(readlink -f "$1"); src=$(readlink -f "$2")
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-ordering.XXXXXX")
trap 'rm -rf "$dir"' EXIT
for fig in 6 7 8 9; do
  for seed in $(seq 1 10); do
    "$bin/uavcov" sim "$src/scenarios/fig$fig.yaml" --seed "$seed" --out "$dir/fig$fig-$seed" -q --no-plots >/dev/null
  done
done
python3 - "$dir" <<'PY'
import json, statistics, sys
d = sys.argv[1]
median = {f: statistics.median(json.load(open(f"{d}/fig{f}-{s}/report.json"))["max_revisit_s"]
                               for s in range(1, 11)) for f in (6, 7, 8, 9)}
print("median tau: coverage %.1f, Alg1 %.1f, Alg2 %.1f, Alg3 %.1f" % (median[7], median[6], median[8], median[9]))
problems = []
if not median[7] > median[6] > median[8] > median[9]:
    problems.append("the order coverage > Alg1 > Alg2 > Alg3 does not hold")
# The paper: about 160 s (Alg 1), 100 s (Alg 2), 80 s (Alg 3); ours must be of that size.
for fig, paper in ((6, 160.0), (8, 100.0), (9, 80.0)):
    if not 0.6 * paper <= median[fig] <= 1.4 * paper:
        problems.append(f"fig{fig}: median {median[fig]:.1f} s is far from the paper's {paper:.0f} s")
for p in problems:
    print("FAIL:", p)
sys.exit(1 if problems else 0)
PY
