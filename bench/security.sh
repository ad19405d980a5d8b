#!/usr/bin/env bash
# The cost of DDS Security: lockstep ticks/s of fig9 (seed 3) with and without --secure, as the
# world measures them, alternating open and secured runs so that both see the same machine load.
# With perf installed, each run is also counted by `perf stat -e task-clock` (every process of
# the run, start-up and shutdown included) and the table gives the CPU per tick: on a shared
# machine the rate moves with the load, the CPU a tick takes much less.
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

rate() {  # rate LOG: "TICKS TICKS_PER_S", the world's
  sed -n -E 's/.*\[world\]: ([0-9]+) ticks in [0-9.]+ s \(([0-9.]+) ticks\/s\).*/\1 \2/p' "$1" | tail -1
}

counter=()
command -v perf >/dev/null && counter=(perf stat -x, -e task-clock -o)
declare -A rates=([open]="" [secure]="") cpu=([open]="" [secure]="")
for ((i = 1; i <= repeats; ++i)); do
  for mode in open secure; do
    extra=()
    [[ $mode == secure ]] && extra=(--security "$work/certs")
    # A failed run says why (under set -e it used to end the script without a word).
    code=0
    wrap=(); ((${#counter[@]})) && wrap=("${counter[@]}" "$work/$mode-$i.perf")
    "${wrap[@]}" timeout 300 "$build/bin/uavcov" run "$here/../scenarios/fig9.yaml" --seed 3 \
      --out "$work/$mode-$i" --no-plots "${extra[@]}" >/dev/null 2>"$work/$mode-$i.log" || code=$?
    if ((code != 0)); then
      echo "$mode run $i failed (exit $code):" >&2; tail -5 "$work/$mode-$i.log" >&2; exit 1
    fi
    read -r ticks r <<<"$(rate "$work/$mode-$i.log")"
    [[ -n ${r:-} ]] || { echo "no ticks/s line in $mode run $i:" >&2; tail -5 "$work/$mode-$i.log" >&2; exit 1; }
    rates[$mode]+="$r "
    if ((${#counter[@]})); then
      ms=$(sed -n -E 's/^([0-9.]+),[^,]*,task-clock.*/\1/p' "$work/$mode-$i.perf")
      cpu[$mode]+="$(python3 -c "print($ms / $ticks)") "
    fi
  done
done
python3 - "${rates[open]}" "${rates[secure]}" "${cpu[open]}" "${cpu[secure]}" <<'PY'
import statistics, sys
open_, secure, open_cpu, secure_cpu = ([float(x) for x in a.split()] for a in sys.argv[1:5])
if open_cpu:
    print("| fig9 lockstep, seed 3 | runs (ticks/s) | median ticks/s | CPU ms per tick (runs) | median |")
    print("| --- | --- | --- | --- | --- |")
else:
    print("| fig9 lockstep, seed 3 | runs (ticks/s) | median ticks/s |")
    print("| --- | --- | --- |")
for name, values, cpu in (("open", open_, open_cpu), ("--secure", secure, secure_cpu)):
    row = f"| {name} | {', '.join(f'{v:.0f}' for v in values)} | {statistics.median(values):.0f} |"
    if cpu:
        row += f" {', '.join(f'{v:.3f}' for v in cpu)} | {statistics.median(cpu):.3f} |"
    print(row)
ratio = statistics.median(secure) / statistics.median(open_)
print(f"\nSecured / open: {ratio:.2f} in ticks/s (median against median)", end="")
if open_cpu:
    print(f", {statistics.median(secure_cpu) / statistics.median(open_cpu):.2f} in CPU per tick", end="")
print(".")
PY
