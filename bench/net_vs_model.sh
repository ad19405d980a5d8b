#!/usr/bin/env bash
# The real network against the link model (docs/reliability.md "The real network against the
# model"): the real-time loss cases of tests/net (namespaces, veth, nftables drops on the
# receiving UAV, UDP) run REPEATS times at each UAV-UAV loss and radio QoS, beside `uavcov sim`
# with comm.loss at the same levels over as many seeds. Per run: tau and the links table's
# delivery ratio, longest outage and median age (every UAV-UAV link carries the loss rule).
#   bench/net_vs_model.sh BIN_DIR OUT_DIR [--scenario fig9|team4] [--repeats K]
#       [--loss 0,10,30,50] [--radio reliable,best_effort] [--duration S] [--rate R] [--check]
#       [--summary-only]
# Needs root (namespaces, nftables). Writes OUT_DIR/runs.csv (one row per run), summary.csv and
# summary.md (median and min-max per loss, radio and source). --check: exits 1 unless the
# comparison holds (what tests/net's net_vs_model case asserts; docs/reliability.md).
# --summary-only: no runs, the tables again from what OUT_DIR holds.
# Repeat i flies the mission with seed i, real and modelled alike.
set -euo pipefail
usage() {
  echo "usage: $0 BIN_DIR OUT_DIR [--scenario fig9|team4] [--repeats K] [--loss 0,10,30,50]" \
    "[--radio reliable,best_effort] [--duration S] [--rate R] [--check] [--summary-only]" >&2
  exit 2
}
[[ $# -ge 2 ]] || usage
bin=$(readlink -f "$1")
out=$2
shift 2
scenario=fig9 repeats=5 losses=0,10,30,50 radios=reliable,best_effort duration="" rate=20
check=0 runs=1
while (($#)); do
  case $1 in
    --scenario) scenario=${2:?}; shift 2 ;;
    --repeats) repeats=${2:?}; shift 2 ;;
    --loss) losses=${2:?}; shift 2 ;;
    --radio) radios=${2:?}; shift 2 ;;
    --duration) duration=${2:?}; shift 2 ;;
    --rate) rate=${2:?}; shift 2 ;;
    --check) check=1; shift ;;
    --summary-only) runs=0; shift ;;
    *) usage ;;
  esac
done
[[ $scenario =~ ^(fig9|team4)$ && $repeats =~ ^[1-9][0-9]*$ && $losses =~ ^[0-9]+(,[0-9]+)*$ &&
  $radios =~ ^(reliable|best_effort)(,(reliable|best_effort))*$ && $rate =~ ^[0-9.]+$ &&
  $duration =~ ^[0-9.]*$ ]] || usage
((EUID == 0)) || { echo "$0: needs root (network namespaces, nftables)" >&2; exit 2; }
src=$(cd "$(dirname "$0")/.." && pwd)
IFS=, read -ra loss_list <<<"$losses"
IFS=, read -ra radio_list <<<"$radios"
mkdir -p "$out"
out=$(readlink -f "$out")
if ((runs)); then
  rm -rf "$out/net" "$out/model"
  mkdir -p "$out/net" "$out/model"
fi

# One net run at a time, in the background so that the trap can stop it: net_test.sh's own
# trap kills its processes and removes its namespaces; what a killed one left is removed here.
child=""
stop_child() {
  [[ -n $child ]] || return 0
  local inner
  inner=$(pgrep -P "$child" || true)  # net_test.sh under timeout: its namespaces are un<pid>-*
  kill -TERM "$child" 2>/dev/null || true
  timeout 30 tail --pid="$child" -f /dev/null 2>/dev/null || kill -KILL "$child" 2>/dev/null || true
  local p ns
  for p in $inner; do
    for ns in $(ip netns list | awk -v p="un$p-" 'index($1, p) == 1 { print $1 }'); do
      ip netns del "$ns" 2>/dev/null || true
    done
  done
  child=""
}
trap stop_child EXIT
trap 'exit 1' INT TERM

net_run() {  # net_run LOSS RADIO SEED: one real-time mission, its report in $out/net/...
  local loss=$1 radio=$2 seed=$3 case=loss-$scenario-$1 rc=0
  [[ $radio == best_effort ]] && case+=-be
  local keep=$out/net/$scenario-$loss-$radio-seed$seed
  read -r load _ </proc/loadavg
  UAVCOV_NET_KEEP=$keep UAVCOV_NET_SEED=$seed UAVCOV_NET_DURATION=$duration UAVCOV_NET_RATE=$rate \
    timeout --kill-after=30 400 nice -n 10 bash "$src/tests/net/net_test.sh" "$case" "$bin" "$src" \
    >"$keep.log" 2>&1 &
  child=$!
  wait "$child" || rc=$?
  child=""
  echo "$load" >"$keep.load"
  echo "net   $case seed $seed: exit $rc, load $load," \
    "$(grep -o 'tau=[0-9.]*' "$keep.log" || echo no tau)"
}

model_runs() {  # model_runs RADIO: uavcov sweep over the losses and seeds 1..REPEATS
  local radio=$1 p=() l
  for l in "${loss_list[@]}"; do p+=("$(python3 -c "print($l / 100)")"); done
  local set_duration=()
  [[ -n $duration ]] && set_duration=(--set "duration=$duration")
  # A lone loss is given twice: a sweep needs a list.
  ((${#p[@]} > 1)) || p+=("${p[0]}")
  nice -n 10 "$bin/uavcov" sweep "$src/scenarios/$scenario.yaml" \
    --set "comm.loss=$(IFS=,; echo "${p[*]}")" \
    --set "comm.radio=$radio" "${set_duration[@]}" --seeds "$repeats" -j 1 --keep-runs \
    --out "$out/model/$radio" --no-plots -q >/dev/null
}

if ((runs)); then
  for radio in "${radio_list[@]}"; do model_runs "$radio"; done
  # Repeats outermost, so that a change of the machine's load falls on every loss and QoS alike.
  for ((seed = 1; seed <= repeats; seed++)); do
    for loss in "${loss_list[@]}"; do
      for radio in "${radio_list[@]}"; do net_run "$loss" "$radio" "$seed"; done
    done
  done
fi

python3 - "$out" "$scenario" "$check" "$rate" <<'PY'
import csv, glob, json, os, re, statistics, sys
out, scenario, check, rate = sys.argv[1], sys.argv[2], sys.argv[3] == "1", sys.argv[4]

def links(report):
    ls = report["links"]
    ticks = report["duration_s"] / report["dt_s"]
    return dict(links=len(ls), ticks_missed=report["ticks_missed"],
                # the share of the mission's ticks at which the receiving UAV counted the link:
                # from its first state received (discovery over a lossy link takes seconds),
                # less the ticks real time skipped on a loaded machine
                link_up=sum(l["ticks"] for l in ls) / max(1, len(ls)) / ticks,
                delivery=sum(l["delivery_ratio"] for l in ls) / max(1, len(ls)),
                outage=max([l["longest_outage_s"] for l in ls] or [0]),
                age=max([l["median_age_s"] for l in ls] or [0]))

rows = []
for path in sorted(glob.glob(f"{out}/net/*.log")):
    base = path[:-4]
    loss, radio, seed = re.match(rf".*/{scenario}-(\d+)-(\w+)-seed(\d+)$", base).groups()
    log = open(path).read()
    ok = re.search(r"^ok   \[", log, re.M) is not None
    row = dict(source="net", scenario=scenario, loss=int(loss), radio=radio, seed=int(seed),
               ok=ok, load=float(open(base + ".load").read()),
               dropped=int((re.search(r"dropped_packets=(\d+)", log) or [0, 0])[1]))
    if os.path.exists(f"{base}/report.json"):
        r = json.load(open(f"{base}/report.json"))
        row.update(tau=r["max_revisit_s"], **links(r))
    rows.append(row)
for path in sorted(glob.glob(f"{out}/model/*/runs/*/report.json")):
    radio = path.split("/")[-4]
    loss, seed = re.search(r"comm\.loss-([0-9.]+)_seed(\d+)/report\.json$", path).groups()
    r = json.load(open(path))
    rows.append(dict(source="model", scenario=scenario, loss=round(100 * float(loss)), radio=radio,
                     seed=int(seed), ok=True, tau=r["max_revisit_s"], **links(r)))
# A lone loss was swept twice: one row per run.
rows = list({(r["source"], r["loss"], r["radio"], r["seed"]): r for r in rows}.values())

fields = ["source", "scenario", "loss", "radio", "seed", "ok", "tau", "links", "delivery",
          "outage", "age", "link_up", "ticks_missed", "dropped", "load"]
with open(f"{out}/runs.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fields, extrasaction="ignore")
    w.writeheader()
    w.writerows(rows)

def spread(values, digits):
    if not values:
        return "-"
    fmt = f"{{:.{digits}f}}"
    median, low, high = (fmt.format(v) for v in (statistics.median(values), min(values), max(values)))
    return f"{median} ({low}-{high})"

groups = {}
for r in rows:
    groups.setdefault((r["loss"], r["radio"], r["source"]), []).append(r)
summary = []
for (loss, radio, source), rs in sorted(groups.items()):
    done = [r for r in rs if "tau" in r]
    summary.append(dict(loss=loss, radio=radio, source=source, runs=len(rs),
                        failed=sum(not r["ok"] for r in rs),
                        tau=spread([r["tau"] for r in done], 1),
                        delivery=spread([r["delivery"] for r in done], 3),
                        outage=spread([r["outage"] for r in done], 1),
                        age=spread([r["age"] for r in done], 2),
                        link_up=spread([r["link_up"] for r in done], 2),
                        dropped=spread([r["dropped"] for r in done if source == "net"], 0),
                        load=spread([r["load"] for r in rs if source == "net"], 1)))
with open(f"{out}/summary.csv", "w", newline="") as f:
    w = csv.DictWriter(f, list(summary[0]))
    w.writeheader()
    w.writerows(summary)
with open(f"{out}/summary.md", "w") as f:
    f.write(f"{scenario}, real time x{rate} (net) against `uavcov sim` (model); median (min-max) "
            "over the runs; delivery: mean over the UAV-UAV links; outage: the longest on any "
            "link; age: the largest median age of a link; link up: the share of the mission's "
            "ticks a link was counted (from its first state received)\n\n")
    f.write("| loss % | radio | source | runs (failed) | τ (s) | delivery | longest outage (s) "
            "| median age (s) | link up | packets dropped | load (1 min) |\n")
    f.write("| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n")
    for s in summary:
        f.write(f"| {s['loss']} | {s['radio']} | {s['source']} | {s['runs']} ({s['failed']}) | "
                f"{s['tau']} | {s['delivery']} | {s['outage']} | {s['age']} | {s['link_up']} | "
                f"{s['dropped']} | {s['load']} |\n")
print(open(f"{out}/summary.md").read())

if check:
    # The comparison holds: every real run a sane mission with all its links (net_test.sh); the
    # model's delivery 1 - p within 0.03; the real best-effort delivery 1 - p within 0.1
    # (nftables drops a packet as the model drops a state); the real reliable delivery no lower
    # than 1 - p - 0.1 (it may repair some); and the radio setting on the wire: a reliable
    # writer's heartbeats, acknowledgements and repairs cross the lossy link too, so its rule
    # drops about twice the best-effort one's packets (2.0-2.3 times measured at 10 and 30 %,
    # asserted above 1.5; at 50 % discovery over the lossy link makes it erratic).
    bad = []
    for r in rows:
        if r["source"] == "net" and not r["ok"]:
            bad.append(f"net run failed: {r}")
        if "delivery" not in r:
            bad.append(f"no links table: {r}")
    for r in rows:
        if "delivery" not in r:
            continue
        expected = 1 - r["loss"] / 100
        if r["source"] == "model" and abs(r["delivery"] - expected) > 0.03:
            bad.append(f"model delivery {r['delivery']:.3f}, not {expected:.2f}: {r}")
        net_be = r["source"] == "net" and r["radio"] == "best_effort"
        if net_be and abs(r["delivery"] - expected) > 0.1:
            bad.append(f"best-effort delivery {r['delivery']:.3f}, not within 0.1 of "
                       f"{expected:.2f}: {r}")
        if r["source"] == "net" and r["radio"] == "reliable" and r["delivery"] < expected - 0.1:
            bad.append(f"reliable delivery {r['delivery']:.3f}, below {expected:.2f} - 0.1: {r}")
    net = {(r["loss"], r["radio"], r["seed"]): r for r in rows if r["source"] == "net" and r["ok"]}
    for (loss, radio, seed), r in net.items():
        be = net.get((loss, "best_effort", seed))
        if radio == "reliable" and 0 < loss < 50 and be and r["dropped"] < 1.5 * be["dropped"]:
            bad.append(f"reliable dropped {r['dropped']} packets, best effort {be['dropped']}: "
                       f"under 1.5 times at {loss} %, the radio setting did not reach the wire")
    for b in bad:
        print("FAIL", b, file=sys.stderr)
    sys.exit(1 if bad else 0)
PY
