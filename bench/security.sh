#!/usr/bin/env bash
# The cost of DDS Security: lockstep ticks/s of fig9 (seed 3) with and without --secure, as the
# world measures them, alternating open and secured runs so that both see the same machine load.
# Runs itself inside tools/isolated (its own network namespace), as every DDS process here.
#   bench/security.sh [BUILD_DIR] [REPEATS]      (defaults: build, 3)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [[ ${UAVCOV_ISOLATED:-} != 1 ]]; then
  UAVCOV_ISOLATED=1 exec "$here/../tools/isolated" env UAVCOV_ISOLATED=1 bash "$0" "$@"
fi
build=$(readlink -f "${1:-$here/../build}")
repeats=${2:-3}
work=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-security-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT
# Made once and reused, so certificate making is not in the measurement (it is not in the
# world's ticks/s anyway).
"$build/bin/uavcov" certs "$work/certs" --uavs 2 >/dev/null

rate() {  # rate LOG: the world's ticks/s
  sed -n -E 's/.*\[world\]: [0-9]+ ticks in [0-9.]+ s \(([0-9.]+) ticks\/s\).*/\1/p' "$1" | tail -1
}

declare -A rates=([open]="" [secure]="")
for ((i = 1; i <= repeats; ++i)); do
  for mode in open secure; do
    extra=()
    [[ $mode == secure ]] && extra=(--security "$work/certs")
    # A failed run says why (under set -e it used to end the script without a word).
    code=0
    timeout 300 "$build/bin/uavcov" run "$here/../scenarios/fig9.yaml" --seed 3 \
      --out "$work/$mode-$i" --no-plots "${extra[@]}" >/dev/null 2>"$work/$mode-$i.log" || code=$?
    if ((code != 0)); then
      echo "$mode run $i failed (exit $code):" >&2; tail -5 "$work/$mode-$i.log" >&2; exit 1
    fi
    r=$(rate "$work/$mode-$i.log")
    [[ -n $r ]] || { echo "no ticks/s line in $mode run $i:" >&2; tail -5 "$work/$mode-$i.log" >&2; exit 1; }
    rates[$mode]+="$r "
  done
done
python3 - "${rates[open]}" "${rates[secure]}" <<'PY'
import statistics, sys
open_, secure = ([float(x) for x in a.split()] for a in sys.argv[1:3])
print("| fig9 lockstep, seed 3 | runs (ticks/s) | median ticks/s |")
print("| --- | --- | --- |")
for name, values in (("open", open_), ("--secure", secure)):
    print(f"| {name} | {', '.join(f'{v:.0f}' for v in values)} | {statistics.median(values):.0f} |")
cost = 1 - statistics.median(secure) / statistics.median(open_)
print(f"\nSecured runs are {100 * cost:.0f}% slower (median against median).")
PY
