#!/usr/bin/env bash
# Faults over a real network: world + monitor on one "host", each UAV on its own, hosts being
# network namespaces joined by veth links through a bridge (netns.sh), UDP only. Loss is made
# with nftables on the receiving host, partitions by taking a link down. One case per CTest
# entry; each prints its measurements as "RESULT key=value ..." lines (docs/reliability.md).
#   net_test.sh CASE BIN_DIR PROJECT_SOURCE_DIR
# For repeated runs (bench/net_vs_model.sh), the loss cases take UAVCOV_NET_SEED (the mission's
# seed) and UAVCOV_NET_DURATION (simulated seconds) from the environment, and any case leaves
# its report folder and the processes' logs in UAVCOV_NET_KEEP if set.
# Waiting is on log lines (grep on a followed file) or on process exit, always under `timeout`.
set -uo pipefail
[[ $# -eq 3 ]] || { echo "usage: $0 CASE BIN_DIR PROJECT_SOURCE_DIR" >&2; exit 2; }
case=$1
bin=$(readlink -f "$2")
src=$(readlink -f "$3")
here=$(dirname "$(readlink -f "$0")")
# shellcheck source=netns.sh
source "$here/netns.sh"
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-net-$case.XXXXXX")
set -m  # each background job in its own process group
pids=()
failures=0
rate=${UAVCOV_NET_RATE:-20}  # simulated seconds per wall second in real-time cases

cleanup() {
  for pid in "${pids[@]}"; do kill -TERM -- "-$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    timeout 10 tail --pid="$pid" -f /dev/null 2>/dev/null || kill -KILL -- "-$pid" 2>/dev/null
  done
  net_down
  if ((failures > 0)); then
    for log in "$dir"/*.log; do [[ -f $log ]] && { echo "---- $log" >&2; tail -n 25 "$log" >&2; }; done
  fi
  if [[ -n ${UAVCOV_NET_KEEP:-} && -d $dir/report ]]; then
    mkdir -p "$UAVCOV_NET_KEEP" && cp -r "$dir/report/." "$dir"/*.log "$UAVCOV_NET_KEEP/"
  fi
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail() { echo "FAIL [$case]: $*" >&2; failures=$((failures + 1)); }
result() { echo "RESULT case=$case $*"; }
now() { date +%s.%N; }
elapsed() { python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$1" "$2"; }

# start NAME HOST CMD...: CMD on HOST in the background, output in $dir/NAME.log.
start() {
  local name=$1 host=$2; shift 2
  on "$host" "$@" >"$dir/$name.log" 2>&1 &
  pids+=($!)
  eval "pid_$name=$!"
}

# wait_line NAME PATTERN SECONDS: true once NAME's log has a line matching PATTERN.
wait_line() { timeout "$3" grep -q -m1 -E "$2" <(tail -n +1 -F "$dir/$1.log" 2>/dev/null); }

# mark NAME, then wait_new NAME PATTERN SECONDS: as wait_line, for lines written after the mark.
declare -A marks
mark() { marks[$1]=$(wc -l <"$dir/$1.log"); }
wait_new() {
  timeout "$3" grep -q -m1 -E "$2" <(tail -n +$((${marks[$1]:-0} + 1)) -F "$dir/$1.log" 2>/dev/null)
}

# wait_sim NAME T SECONDS: true once the monitor NAME's progress reaches simulated time T.
wait_sim() {
  # (Not awk: mawk reads a pipe in blocks and would see the line late.)
  timeout "$3" bash -c 'while IFS= read -r line; do
      [[ $line =~ \[monitor\]:\ t\ =\ +([0-9]+) ]] && ((BASH_REMATCH[1] >= $1)) && exit 0
    done; exit 1' wait_sim "$2" < <(tail -n +1 -F "$dir/$1.log" 2>/dev/null)
}

# wait_exit PID SECONDS: the exit status of a background job, 124 if it outlived SECONDS.
wait_exit() {
  timeout "$2" tail --pid="$1" -f /dev/null || return 124
  wait "$1"
}

json() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print($2)" "$1"; }

uav_hosts() { local i; for ((i = 1; i <= $1; i++)); do echo "uav$i"; done; }

# fly SCENARIO N [WORLD_ARGS...]: world and monitor on host "world", UAV i on host "uav$i";
# every process also gets the bus options in the array bus_args (e.g. --security DIR).
bus_args=()
fly() {
  local scenario=$1 n=$2; shift 2
  local i
  for ((i = 1; i <= n; i++)); do
    start "uav$i" "uav$i" "$bin/uavcov-uav" --id "$i" --transport udp "${bus_args[@]}"
  done
  start monitor world "$bin/uavcov-monitor" --transport udp --out "$dir/report" "${bus_args[@]}"
  start world world "$bin/uavcov-world" "$scenario" --transport udp --start-timeout 60 "${bus_args[@]}" "$@"
}

# finish SECONDS: waits for the world and the monitor to end the mission.
finish() {
  local rc
  wait_exit "$pid_world" "$1"; rc=$?
  ((rc == 0)) || fail "world exited with $rc"
  wait_exit "$pid_monitor" 30; rc=$?
  ((rc == 0)) || fail "monitor exited with $rc"
}

# A report for the whole mission, every target seen, tau in (0, bound).
expect_sane_report() {
  local report=$1/report.json bound=$2
  [[ -f $report ]] || { fail "no report at $report"; return 1; }
  [[ $(json "$report" "all(t['visits'] > 0 for t in r['targets'])") == True ]] || fail "a target was never seen"
  [[ $(json "$report" "0 < r['max_revisit_s'] < $bound") == True ]] ||
    fail "tau out of range (0, $bound): $(json "$report" "r['max_revisit_s']")"
}

# links_result REPORT: the links table summed up, as RESULT fields: the mean and smallest
# delivery ratio over the directed links, the longest outage and the largest median age.
links_result() {
  json "$1" "'links=%d delivery_mean=%.3f delivery_min=%.3f longest_outage_s=%.1f median_age_max_s=%.2f' % (
    len(r['links']), sum(l['delivery_ratio'] for l in r['links']) / max(1, len(r['links'])),
    min([l['delivery_ratio'] for l in r['links']] or [0]), max([l['longest_outage_s'] for l in r['links']] or [0]),
    max([l['median_age_s'] for l in r['links']] or [0]))"
}

scenario_of() { case $1 in fig9) echo "$src/scenarios/fig9.yaml 2" ;; team4) echo "$src/scenarios/team4.yaml 4" ;; esac; }

case $case in
  loss-*)
    # loss-SCENARIO-PERCENT[-be]: each UAV drops PERCENT % of what its teammates send it (the
    # radio); the world's links (camera, physics) are clean. UAVs fly on the last shared data.
    # With -be the UAV states go best effort (comm.radio), so a lost packet stays lost instead of
    # coming late.
    IFS=- read -r _ name percent qos <<<"$case"
    radio=reliable; [[ ${qos:-} == be ]] && radio=best_effort
    read -r scenario n <<<"$(scenario_of "$name")"
    mapfile -t uavs < <(uav_hosts "$n")
    net_up world "${uavs[@]}" || { fail "namespaces"; exit 1; }
    radio_set=(); [[ $radio == best_effort ]] && radio_set=(--set comm.radio=best_effort)
    [[ -n ${UAVCOV_NET_SEED:-} ]] && radio_set+=(--seed "$UAVCOV_NET_SEED")
    [[ -n ${UAVCOV_NET_DURATION:-} ]] && radio_set+=(--set "duration=$UAVCOV_NET_DURATION")
    fly "$scenario" "$n" --mode realtime --rate "$rate" "${radio_set[@]}"
    if ((percent > 0)); then
      # The drop rules go in once the team flies (the monitor's first progress line, 5 wall
      # seconds in): what is measured is the radio's loss, not discovery across it, which at
      # 50 % sometimes took longer than a 25 s mission (docs/reliability.md).
      wait_sim monitor 0 60 || fail "the mission made no progress"
      for a in "${uavs[@]}"; do for b in "${uavs[@]}"; do
        [[ $a == "$b" ]] || loss "$a" "$b" "$percent" || fail "loss rule on $a"
      done; done
    fi
    finish 200
    expect_sane_report "$dir/report" 400
    r=$dir/report/report.json
    if [[ -f $r ]]; then
      # Every directed link is in the links table; what it delivered follows the loss: reliable
      # states come late rather than not at all, best-effort ones are lost about as often as
      # the rule drops them.
      [[ $(json "$r" "len(r['links'])") == $((n * (n - 1))) ]] || fail "links table: $(json "$r" "r['links']")"
      if [[ $radio == best_effort ]]; then
        [[ $(json "$r" "all(abs(l['delivery_ratio'] - (1 - $percent / 100)) < 0.1 for l in r['links'])") == True ]] ||
          fail "best-effort delivery not about $((100 - percent)) %: $(json "$r" "[l['delivery_ratio'] for l in r['links']]")"
      fi
    fi
    drops=0
    for a in "${uavs[@]}"; do drops=$((drops + $(dropped "$a"))); done
    if ((percent > 0 && drops == 0)); then fail "the loss rules dropped nothing"; fi
    r=$dir/report/report.json
    [[ -f $r ]] && result "scenario=$name loss=$percent radio=$radio tau=$(json "$r" "round(r['max_revisit_s'], 1)")" \
      "dropped_packets=$drops ticks_missed=$(json "$r" "r['ticks_missed']") $(links_result "$r")"
    ;;

  kill-rejoin)
    # SIGKILL UAV 2 mid-mission: UAV 1 must drop it from its partition (liveliness) and cover
    # all the targets; a restarted UAV 2 is briefed from the durable topics and flies its share.
    net_up world uav1 uav2 || { fail "namespaces"; exit 1; }
    fly "$src/scenarios/fig9.yaml" 2 --mode realtime --rate 10 --set duration=400
    wait_sim monitor 100 60 || fail "the mission did not reach t = 100 s"
    mark uav1
    kill -KILL "$pid_uav2"
    t_kill=$(now)
    wait_new uav1 "teammate 2 lost" 10 || fail "UAV 1 kept UAV 2 in its partition"
    t_reassign=$(now)
    wait_line world "UAV 2 lost \(liveliness\)" 10 || fail "the world did not drop UAV 2"
    wait_sim monitor 250 60 || fail "the mission did not reach t = 250 s"
    mv "$dir/uav2.log" "$dir/uav2-first.log"
    t_restart=$(now)
    start uav2 uav2 "$bin/uavcov-uav" --id 2 --transport udp
    wait_new uav1 "teammate 2 joined" 20 || fail "UAV 1 did not see UAV 2 rejoin"
    t_rejoin=$(now)
    wait_line uav2 "ready" 5 || fail "the restarted UAV 2 was not briefed"
    finish 120
    expect_sane_report "$dir/report" 400
    # Takeover: a target UAV 2 was covering before the kill is seen by UAV 1 alone between the
    # kill (t ~ 100 s) and the rejoin (t ~ 250 s). (How many targets one UAV gets round in those
    # 145 s varies with real-time timing: 3 to 5 were seen.) After the rejoin UAV 2 sees
    # targets again.
    v=$dir/report/visits.csv
    if [[ -f $v ]]; then
      share2=$(awk -F, 'NR > 1 && $2 < 100 && $4 ~ /(^|;)2(;|$)/ { print $1 }' "$v" | sort -u)
      taken=$(awk -F, 'NR > 1 && $2 > 105 && $2 < 250 && $4 == "1" { print $1 }' "$v" | sort -u |
        comm -12 - <(echo "$share2") | grep -c .)
      [[ -n $share2 ]] || fail "UAV 2 saw no target before the kill: nothing to take over"
      ((taken > 0)) || fail "UAV 1 saw none of UAV 2's targets ($(echo $share2)) between the kill and the rejoin"
      back=$(awk -F, 'NR > 1 && $2 > 260 && $4 ~ /(^|;)2(;|$)/' "$v" | wc -l)
      ((back > 0)) || fail "the rejoined UAV 2 saw no target"
    fi
    result "reassign_s=$(elapsed "$t_kill" "$t_reassign") rejoin_s=$(elapsed "$t_restart" "$t_rejoin")" \
      "rate=10 tau=$(json "$dir/report/report.json" "round(r['max_revisit_s'], 1)")"
    ;;

  partition)
    # A UAV's radio cut both ways for a while (nftables, 100 %): both keep flying on their own
    # belief (each alone in its partition), and are a team again once it heals.
    net_up world uav1 uav2 || { fail "namespaces"; exit 1; }
    fly "$src/scenarios/fig9.yaml" 2 --mode realtime --rate 10 --set duration=300
    wait_sim monitor 60 60 || fail "the mission did not reach t = 60 s"
    mark uav1; mark uav2
    loss uav1 uav2 100 && loss uav2 uav1 100 || fail "partition rules"
    wait_new uav1 "teammate 2 lost" 10 || fail "UAV 1 kept UAV 2 across the partition"
    wait_new uav2 "teammate 1 lost" 10 || fail "UAV 2 kept UAV 1 across the partition"
    mark uav1; mark uav2
    wait_sim monitor 150 60 || fail "the mission stopped during the partition"
    ip netns exec "$(net_ns uav1)" nft flush table inet uavcov_loss
    ip netns exec "$(net_ns uav2)" nft flush table inet uavcov_loss
    t_heal=$(now)
    wait_new uav1 "teammate 2 joined" 20 || fail "UAV 1 did not see UAV 2 again"
    wait_new uav2 "teammate 1 joined" 20 || fail "UAV 2 did not see UAV 1 again"
    t_team=$(now)
    finish 120
    expect_sane_report "$dir/report" 300
    v=$dir/report/visits.csv
    for u in 1 2; do
      n=$(awk -F, -v u="$u" 'NR > 1 && $2 > 70 && $2 < 150 && $4 ~ "(^|;)" u "(;|$)"' "$v" | wc -l)
      ((n > 0)) || fail "UAV $u saw nothing while partitioned"
    done
    result "heal_to_team_s=$(elapsed "$t_heal" "$t_team")"
    ;;

  monitor-restart)
    # A monitor from the start (the reference), one that starts late and is stopped mid-mission,
    # and one started after it: each reports the period it saw, correctly.
    net_up world uav1 uav2 || { fail "namespaces"; exit 1; }
    fly "$src/scenarios/fig9.yaml" 2 --mode realtime --rate 10 --set duration=300
    wait_sim monitor 80 60 || fail "the mission did not reach t = 80 s"
    start late world "$bin/uavcov-monitor" --transport udp --out "$dir/late"
    wait_sim late 180 60 || fail "the late monitor made no progress"
    kill -TERM "$pid_late"
    wait_exit "$pid_late" 30 || fail "the late monitor failed on SIGTERM"
    t_stop=$(now)
    start again world "$bin/uavcov-monitor" --transport udp --out "$dir/again"
    wait_line again "joined late" 20 || fail "the restarted monitor did not join"
    t_again=$(now)
    finish 120
    wait_exit "$pid_again" 30 || fail "the restarted monitor failed"
    for m in late again; do
      r=$dir/$m/report.json
      [[ -f $r ]] || { fail "no report from the $m monitor"; continue; }
      [[ $(json "$r" "r['observed_from_s'] > 50") == True ]] || fail "$m: observed_from_s $(json "$r" "r['observed_from_s']")"
      [[ $(json "$r" "r['ticks_missed'] <= 0.02 * r['ticks_recorded']") == True ]] || fail "$m: ticks missed $(json "$r" "r['ticks_missed']")"
      # Every visit wholly inside the observed period overlaps one of the reference's for the same
      # target (monitors miss different ticks in real time, which can split or trim a visit).
      python3 - "$dir/report" "$dir/$m" <<'EOF' || fail "$m: visits differ from the reference monitor's"
import csv, json, sys
ref, part = sys.argv[1], sys.argv[2]
r = json.load(open(f"{part}/report.json"))
lo, hi = r["observed_from_s"] + 0.2, r["observed_to_s"] - 0.2
rows = lambda d: {(v["target_id"], v["start_s"], v["end_s"]) for v in csv.DictReader(open(f"{d}/visits.csv"))}
inside = {v for v in rows(part) if float(v[1]) > lo and float(v[2]) < hi}
refs = rows(ref)
missing = {v for v in inside if not any(r[0] == v[0] and float(r[1]) <= float(v[2]) and float(r[2]) >= float(v[1]) for r in refs)}
print(f"{len(inside)} visits inside [{lo}, {hi}], {len(missing)} not in the reference")
sys.exit(1 if missing or not inside else 0)
EOF
    done
    result "late_from_s=$(json "$dir/late/report.json" "r['observed_from_s']")" \
      "late_to_s=$(json "$dir/late/report.json" "r['observed_to_s']")" \
      "restart_from_s=$(json "$dir/again/report.json" "r['observed_from_s']")" \
      "restart_join_s=$(elapsed "$t_stop" "$t_again")"
    ;;

  world-restart)
    # The world dies: the UAVs hold and say so; a new world with the same scenario is a new
    # mission, which the running UAVs join from tick 0 (docs/reliability.md).
    net_up world uav1 uav2 || { fail "namespaces"; exit 1; }
    fly "$src/scenarios/fig9.yaml" 2 --mode realtime --rate 10 --set duration=200
    wait_sim monitor 50 60 || fail "the mission did not reach t = 50 s"
    kill -KILL "$pid_world"
    t_kill=$(now)
    wait_line uav1 "holding" 10 && wait_line uav2 "holding" 10 || fail "the UAVs did not hold"
    t_hold=$(now)
    kill -TERM "$pid_monitor"; wait_exit "$pid_monitor" 30
    mv "$dir/world.log" "$dir/world-first.log"
    t_restart=$(now)
    start monitor world "$bin/uavcov-monitor" --transport udp --out "$dir/report"
    start world world "$bin/uavcov-world" "$src/scenarios/fig9.yaml" --transport udp --mode realtime \
      --rate 10 --set duration=200 --start-timeout 30
    wait_line uav1 "re-briefing" 20 && wait_line uav2 "re-briefing" 20 || fail "the UAVs did not re-brief"
    wait_line world "flying" 30 || fail "the new world did not start"
    t_fly=$(now)
    grep -q "start timeout" "$dir/world.log" && fail "the new world started without its UAVs"
    finish 120
    expect_sane_report "$dir/report" 200
    [[ $(json "$dir/report/report.json" "r['observed_from_s']") == 0.0 ]] || fail "the new mission's report starts late"
    result "hold_after_kill_s=$(elapsed "$t_kill" "$t_hold") restart_to_flying_s=$(elapsed "$t_restart" "$t_fly")"
    ;;

  realtime-world-loss)
    # Real time with 30 % loss both ways on UAV 2's link to the world (its clock and camera, its
    # states to the world and the monitor): late ticks are skipped, UAV 2 stays in the world's
    # team, and the mission covers every target. (UAV 2 may hold for a moment: under 30 % loss
    # and a loaded machine the reliable clock can fall 2 s behind; what must not happen is that
    # the world loses it.)
    net_up world uav1 uav2 || { fail "namespaces"; exit 1; }
    loss uav2 world 30 && loss world uav2 30 || fail "loss rules"
    fly "$src/scenarios/fig9.yaml" 2 --mode realtime --rate "$rate"
    finish 200
    expect_sane_report "$dir/report" 400
    grep -q "UAV 2 lost" "$dir/world.log" && fail "the world lost UAV 2"
    r=$dir/report/report.json
    [[ -f $r ]] && {
      drops=$(($(dropped uav2) + $(dropped world)))
      ((drops > 0)) || fail "the loss rules dropped nothing"
      # The world used a state of UAV 2 at nearly every tick (reliable states come late, not never).
      [[ $(json "$r" "r['ticks_missed'] <= 0.05 * r['ticks_recorded']") == True ]] ||
        fail "ticks missed: $(json "$r" "r['ticks_missed']")"
      result "tau=$(json "$r" "round(r['max_revisit_s'], 1)") dropped_packets=$drops" \
        "ticks_missed=$(json "$r" "r['ticks_missed']") worst_state_age_s=$(json "$r" "r['counters']['worst_state_age_s']")" \
        "uav2_states=$(json "$r" "r['topics']['uav_state/uav2']['received']")/$(json "$r" "r['topics']['uav_state/uav2']['expected']")" \
        "$(links_result "$r")"
    }
    ;;

  secure-loss)
    # DDS Security across hosts with a lossy radio: every process holds its identity from one
    # `uavcov certs` folder, UAV-to-UAV links drop 30 % once the team flies, real time. The team
    # covers as an open one does, every link delivers, and an open monitor on the world's host
    # (the control) hears nothing of the mission.
    net_up world uav1 uav2 || { fail "namespaces"; exit 1; }
    "$bin/uavcov" certs "$dir/certs" --uavs 2 >"$dir/certs.log" 2>&1 || fail "uavcov certs exited with $?"
    start open_monitor world "$bin/uavcov-monitor" --transport udp --out "$dir/open"
    bus_args=(--security "$dir/certs")
    fly "$src/scenarios/fig9.yaml" 2 --mode realtime --rate "$rate" --set duration=300
    # The loss starts once the team flies (the monitor's first progress line, 5 wall seconds in),
    # as in the loss cases: discovery and the security handshake across a lossy link can take
    # longer than this short mission. The links table then says whether the secured UAVs found
    # each other.
    wait_sim monitor 0 60 || fail "the mission made no progress"
    loss uav1 uav2 30 && loss uav2 uav1 30 || fail "loss rules"
    finish 200
    expect_sane_report "$dir/report" 300
    kill -INT "$pid_open_monitor" 2>/dev/null
    wait_exit "$pid_open_monitor" 20 >/dev/null
    [[ -e $dir/open/report.json ]] && fail "the open monitor wrote a report of the secured mission"
    r=$dir/report/report.json
    if [[ -f $r ]]; then
      [[ $(json "$r" "len(r['links'])") == 2 ]] || fail "links table: $(json "$r" "r['links']")"
      [[ $(json "$r" "all(l['delivery_ratio'] > 0.5 for l in r['links'])") == True ]] ||
        fail "a secured link delivered too little: $(json "$r" "[l['delivery_ratio'] for l in r['links']]")"
      drops=$(($(dropped uav1) + $(dropped uav2)))
      ((drops > 0)) || fail "the loss rules dropped nothing"
      result "tau=$(json "$r" "round(r['max_revisit_s'], 1)") dropped_packets=$drops $(links_result "$r")"
    fi
    ;;

  lockstep-loss)
    # Lockstep with 30 % loss on UAV 2's world link and a 3 s cut of it: barrier timeouts keep
    # the run going and the report counts them.
    net_up world uav1 uav2 || { fail "namespaces"; exit 1; }
    loss uav2 world 30 || fail "loss rule"
    fly "$src/scenarios/fig9.yaml" 2 --barrier-timeout 0.2 --set duration=300
    # Lockstep runs too fast for progress lines: the cut starts when the world starts flying.
    wait_line world "flying" 60 || fail "the mission did not start"
    link_down uav2
    t_cut=$(now)
    wait_line world "UAV 2 lost" 10 || fail "the world did not drop the cut-off UAV"
    t_lost=$(now)
    mark world
    link_up uav2
    t_up=$(now)
    # Left out, UAV 2 announces its state again on a clock without its frame; the world takes it
    # back into the team.
    wait_new world "UAV 2 joined" 30 || fail "UAV 2 did not rejoin the lockstep team after the cut"
    t_back=$(now)
    finish 200
    r=$dir/report/report.json
    expect_sane_report "$dir/report" 300
    [[ -f $r ]] && {
      [[ $(json "$r" "r['counters']['barrier_timeouts'] > 0") == True ]] || fail "no barrier timeout counted"
      [[ $(json "$r" "r['observed_to_s'] >= 299") == True ]] || fail "the run stopped early"
      ((($(dropped uav2)) > 0)) || fail "the loss rule dropped nothing"
      result "barrier_timeouts=$(json "$r" "int(r['counters']['barrier_timeouts'])") dropped_packets=$(dropped uav2)" \
        "tau=$(json "$r" "round(r['max_revisit_s'], 1)") lost_after_cut_s=$(elapsed "$t_cut" "$t_lost")" \
        "rejoined_after_link_up_s=$(elapsed "$t_up" "$t_back")"
    }
    ;;

  *) echo "unknown case $case" >&2; exit 2 ;;
esac

((failures == 0)) && echo "ok   [$case]"
exit $((failures > 0))
