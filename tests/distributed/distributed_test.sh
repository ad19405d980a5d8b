#!/usr/bin/env bash
# The distributed runtime end to end: real uavcov-world, uavcov-uav and uavcov-monitor processes
# over Fast DDS. Run one case per CTest entry, each inside tools/isolated (its own network
# namespace and /dev/shm), so cases run in parallel without meeting.
#   distributed_test.sh CASE BIN_DIR PROJECT_SOURCE_DIR
# Waiting is on the processes' own log lines (grep on a followed file) or on their exit, each
# bounded by `timeout`; nothing sleeps to synchronise.
set -uo pipefail
[[ $# -eq 3 ]] || { echo "usage: $0 CASE BIN_DIR PROJECT_SOURCE_DIR" >&2; exit 2; }
case=$1
bin=$(readlink -f "$2")
src=$(readlink -f "$3")
fig9=$src/scenarios/fig9.yaml
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-distributed-$case.XXXXXX")
source "$(dirname "${BASH_SOURCE[0]}")/../process_helpers.sh"

# Every topic's samples received equal its expected count, and no tick missed.
expect_complete_report() {
  local report=$1/report.json
  [[ -f $report ]] || { fail "no report at $report"; return; }
  [[ $(json "$report" "r['ticks_missed']") == 0 ]] || fail "ticks missed: $(json "$report" "r['ticks_missed']")"
  [[ $(json "$report" "r['observed_from_s']") == 0.0 ]] || fail "report starts late: $(json "$report" "r['observed_from_s']")"
  local short
  short=$(json "$report" "[k for k,v in r['topics'].items() if k != 'team_belief' and v['received'] != v['expected']]")
  [[ $short == "[]" ]] || fail "topics with samples missing: $short ($(json "$report" "r['topics']"))"
}


case $case in
  determinism)
    # The distributed lockstep run, the in-process runner, and a second distributed run agree
    # to the byte.
    "$bin/uavcov" sim "$fig9" --seed 3 --out "$dir/sim" -q --no-plots >/dev/null || fail "uavcov sim failed"
    for run in first second; do
      # A starved CPU (CI runs tests in parallel) must not look like a silent UAV here.
      # The first run draws its plots, as a plain `uavcov run` does; the second does not.
      plots=(); [[ $run == second ]] && plots=(--no-plots)
      timeout 120 "$bin/uavcov" run "$fig9" --seed 3 --barrier-timeout 20 --out "$dir/$run" -q "${plots[@]}" \
        >"$dir/$run.log" 2>&1 || fail "uavcov run ($run) exited with $?"
    done
    [[ -s $dir/first/snapshots.png && ! -e $dir/second/snapshots.png ]] || fail "plots drawn or skipped wrongly"
    grep -q '<img src="snapshots.png"' "$dir/first/report.html" || fail "the run's page does not show its plots"
    # The monitor's report validates against the schema, counters and topics included.
    ${UAVCOV_PYTHON:-/usr/bin/python3} "$src/tests/figures/check_report.py" "$src/docs/report.schema.json" \
      "$src/docs/report.md" "$dir/first" || fail "the monitor's report.json does not validate"
    same_files "$dir/sim" "$dir/first" visits.csv gaps.csv trajectories.csv
    same_files "$dir/first" "$dir/second" visits.csv gaps.csv trajectories.csv
    expect_complete_report "$dir/first"
    # Our own planner (algorithm: rollout) too: it plays the team forward from the shared states.
    "$bin/uavcov" sim "$fig9" --seed 3 --set algorithm=rollout --out "$dir/sim-rollout" -q --no-plots >/dev/null ||
      fail "uavcov sim (rollout) failed"
    timeout 120 "$bin/uavcov" run "$fig9" --seed 3 --set algorithm=rollout --barrier-timeout 20 \
      --out "$dir/rollout" -q --no-plots >"$dir/rollout.log" 2>&1 || fail "uavcov run (rollout) exited with $?"
    same_files "$dir/sim-rollout" "$dir/rollout" visits.csv gaps.csv trajectories.csv
    # Over uneven ground the planner plans for half the highest point: the briefing must carry it
    # (a UAV once planned for the default height over the bus, and flew another mission).
    uneven=(--seed 3 --set algorithm=rollout --set terrain.kind=procedural --set terrain.max_height=3
            --set duration=150)
    "$bin/uavcov" sim "$fig9" "${uneven[@]}" --out "$dir/sim-rollout-uneven" -q --no-plots >/dev/null ||
      fail "uavcov sim (rollout, uneven) failed"
    timeout 120 "$bin/uavcov" run "$fig9" "${uneven[@]}" --barrier-timeout 20 \
      --out "$dir/rollout-uneven" -q --no-plots >"$dir/rollout-uneven.log" 2>&1 ||
      fail "uavcov run (rollout, uneven) exited with $?"
    same_files "$dir/sim-rollout-uneven" "$dir/rollout-uneven" visits.csv gaps.csv trajectories.csv
    ;;

  determinism-comm)
    # The link model (docs/scenario.md "comm") loses the same states over the bus as in
    # process: independent loss, bursts, and range with latency, on figure 9 and team4. The
    # monitor's links table measures what was delivered.
    team4=$src/scenarios/team4.yaml
    models=(
      "loss:--set comm.loss=0.3"
      "burst:--set comm.burst.mean_length=8 --set comm.burst.bad_fraction=0.3"
      "range:--set comm.range.kind=disk --set comm.range.radius=60 --set comm.latency.fixed_ticks=1 --set comm.latency.jitter_ticks=2"
    )
    for scenario in "$fig9" "$team4"; do
      name=$(basename "$scenario" .yaml)
      for entry in "${models[@]}"; do
        model=${entry%%:*}
        read -r -a sets <<<"${entry#*:}"
        "$bin/uavcov" sim "$scenario" --seed 3 "${sets[@]}" --out "$dir/sim-$name-$model" -q --no-plots \
          >/dev/null || fail "uavcov sim ($name, $model) failed"
        timeout 200 "$bin/uavcov" run "$scenario" --seed 3 "${sets[@]}" --barrier-timeout 20 \
          --out "$dir/run-$name-$model" -q --no-plots >"$dir/run-$name-$model.log" 2>&1 ||
          fail "uavcov run ($name, $model) exited with $?"
        same_files "$dir/sim-$name-$model" "$dir/run-$name-$model" visits.csv gaps.csv trajectories.csv
      done
      # The same seed without loss flies otherwise: the model is not a no-op.
      "$bin/uavcov" sim "$scenario" --seed 3 --out "$dir/sim-$name-clean" -q --no-plots >/dev/null
      cmp -s "$dir/sim-$name-clean/visits.csv" "$dir/sim-$name-loss/visits.csv" &&
        fail "$name: comm.loss=0.3 flew exactly as the perfect links"
      # 30 % loss measured as about 70 % delivered on every directed link, in both reports.
      for report in "$dir/sim-$name-loss" "$dir/run-$name-loss"; do
        n=$(json "$report/report.json" "len(r['uavs']) * (len(r['uavs']) - 1)")
        [[ $(json "$report/report.json" "len(r['links'])") == "$n" ]] ||
          fail "$report: $(json "$report/report.json" "len(r['links'])") links, expected $n"
        [[ $(json "$report/report.json" "all(abs(l['delivery_ratio'] - 0.7) < 0.03 for l in r['links'])") == True ]] ||
          fail "$report: delivery ratios $(json "$report/report.json" "[l['delivery_ratio'] for l in r['links']]")"
      done
    done
    ;;

  unknown-paths)
    # Targets on a random walk the UAVs do not know: the Kalman filters, the lost-target search
    # and the loss accounting give the same result over the bus as in process (seed 1 has a
    # loss found again).
    walk=$src/scenarios/random_walk.yaml
    "$bin/uavcov" sim "$walk" --seed 1 --out "$dir/sim" -q --no-plots >/dev/null || fail "uavcov sim failed"
    timeout 120 "$bin/uavcov" run "$walk" --seed 1 --barrier-timeout 20 --out "$dir/run" -q --no-plots >"$dir/run.log" 2>&1 ||
      fail "uavcov run exited with $?"
    same_files "$dir/sim" "$dir/run" visits.csv gaps.csv trajectories.csv losses.csv
    (($(wc -l <"$dir/run/losses.csv") > 1)) || fail "no loss in losses.csv: the case tests no search"
    (($(json "$dir/run/report.json" "r['search']['found_again']") >= 1)) ||
      fail "no loss found again: the case tests no finished search (pick a seed that has one)"
    expect_complete_report "$dir/run"
    ;;

  discovery-server)
    # `uavcov run --discovery-server` starts a server, every process discovers through it
    # alone, and the launcher stops it at the end.
    "$bin/uavcov" sim "$fig9" --seed 3 --set duration=100 --out "$dir/sim" -q --no-plots >/dev/null
    timeout 120 "$bin/uavcov" run "$fig9" --seed 3 --set duration=100 --barrier-timeout 20 \
      --out "$dir/report" --domain 78 --discovery-server --no-plots >"$dir/run.log" 2>&1 ||
      fail "uavcov run exited with $?"
    same_files "$dir/sim" "$dir/report" visits.csv
    pgrep -f -- "--domain 78" >/dev/null && fail "processes left: $(pgrep -af -- "--domain 78")"
    pgrep -f "fastdds discovery -i 0 -l 127.0.0.1 -p 11811" >/dev/null && fail "the server was left running"
    # The server binary that the `fastdds` script starts too: it would hold the port (this
    # namespace is the test's own, so any socket on it is ours).
    ss -Hlun "sport = :11811" | grep -q . && fail "the discovery server still holds port 11811: $(ss -Hlunp "sport = :11811")"
    ;;

  manual-order)
    # By hand, in separate "terminals": UAVs first, then the world, the monitor last.
    start uav1 "$bin/uavcov-uav" --id 1
    start uav2 "$bin/uavcov-uav" --id 2
    wait_line uav1 "waiting for the mission" 30 && wait_line uav2 "waiting for the mission" 30 ||
      fail "UAVs did not start"
    start world "$bin/uavcov-world" "$fig9" --seed 3 --barrier-timeout 20
    wait_line world "UAV 1 joined" 30 && wait_line world "UAV 2 joined" 30 ||
      fail "the world did not see both UAVs"
    timeout 120 "$bin/uavcov-monitor" --out "$dir/report" >"$dir/monitor.out" 2>"$dir/monitor.log" ||
      fail "monitor exited with $?"
    for name in world uav1 uav2; do
      eval "pid=\$pid_$name"
      wait_exit "$pid" 30; rc=$?
      ((rc == 0)) || fail "$name exited with $rc"
    done
    expect_complete_report "$dir/report"
    "$bin/uavcov" sim "$fig9" --seed 3 --out "$dir/sim" -q --no-plots >"$dir/sim.out"
    same_files "$dir/sim" "$dir/report" visits.csv
    # The monitor alone prints the summary uavcov sim prints (its first line names the mode, its
    # last the report's path).
    grep -q "^  report: $dir/report/report.md$" "$dir/monitor.out" || fail "the monitor printed no summary"
    diff <(sed '1d;/^  report: /d' "$dir/sim.out") <(sed '1d;/^  report: /d' "$dir/monitor.out") ||
      fail "the monitor's summary differs from uavcov sim's"
    ;;

  late-joiner)
    # Lockstep: a UAV that joins a mission in flight reads its teammate's belief snapshot before
    # its first step, and the world takes it into the team. (A long mission, so that it is still
    # flying when the late UAV is up: lockstep fig9 runs at thousands of ticks per second.)
    start monitor "$bin/uavcov-monitor" --out "$dir/report"
    start uav1 "$bin/uavcov-uav" --id 1
    start world "$bin/uavcov-world" "$fig9" --seed 3 --set duration=6000 --start-timeout 3 --barrier-timeout 20
    wait_line world "flying" 60 || fail "the world did not start flying with UAV 1"
    start uav2 "$bin/uavcov-uav" --id 2
    wait_line uav2 "joined a mission in flight" 60 || fail "UAV 2 did not see it joined late"
    wait_line uav2 "briefed by 1 of 1 teammates' snapshots" 30 || fail "UAV 2 was not briefed by UAV 1"
    wait_line world "UAV 2 joined" 30 || fail "the world did not take UAV 2 into the team"
    for name in world uav1 uav2 monitor; do
      eval "pid=\$pid_$name"
      wait_exit "$pid" 180; rc=$?
      ((rc == 0)) || fail "$name exited with $rc"
    done
    [[ $(json "$dir/report/report.json" "r['observed_to_s'] >= 5999") == True ]] ||
      fail "the report does not cover the mission"
    ;;

  realtime)
    # 60 simulated seconds at 20x real time: late data is just late, but nothing should be lost
    # on one host, every UAV stays alive and every target gets seen.
    timeout 120 "$bin/uavcov" run "$fig9" --mode realtime --rate 20 --set duration=60 \
      --out "$dir/report" --no-plots >"$dir/run.log" 2>&1 || fail "uavcov run exited with $?"
    report=$dir/report/report.json
    [[ -f $report ]] || { fail "no report"; exit 1; }
    [[ $(json "$report" "r['runner']") == distributed ]] || fail "not a distributed report"
    [[ $(json "$report" "r['ticks_missed'] <= 6") == True ]] || fail "ticks missed: $(json "$report" "r['ticks_missed']")"
    [[ $(json "$report" "all(t['visits'] > 0 for t in r['targets'])") == True ]] || fail "a target was never seen"
    [[ $(json "$report" "0 < r['max_revisit_s'] < 60") == True ]] || fail "tau out of range: $(json "$report" "r['max_revisit_s']")"
    for uav in 1 2; do
      ratio=$(json "$report" "r['topics']['uav_state/uav$uav']['received'] / r['topics']['uav_state/uav$uav']['expected']")
      [[ $(python3 -c "print($ratio >= 0.95)") == True ]] || fail "UAV $uav states received/expected $ratio"
    done
    ratio=$(json "$report" "r['topics']['target_truth']['received'] / r['topics']['target_truth']['expected']")
    [[ $(python3 -c "print($ratio >= 0.95)") == True ]] || fail "truth received/expected $ratio"
    ;;

  duplicate-id)
    # A second UAV with an id that is already flying refuses to start, and says why.
    start world "$bin/uavcov-world" "$fig9" --mode realtime --start-timeout 60
    start uav1 "$bin/uavcov-uav" --id 1
    wait_line uav1 "ready" 30 || fail "the first UAV 1 did not get ready"
    timeout 60 "$bin/uavcov-uav" --id 1 >"$dir/second.log" 2>&1; rc=$?
    ((rc == 2)) || fail "the second UAV 1 exited with $rc, expected 2"
    grep -q "already flying" "$dir/second.log" || fail "no clear error: $(cat "$dir/second.log")"
    kill -0 "$pid_uav1" 2>/dev/null || fail "the first UAV 1 died"
    ;;

  sigint)
    # Ctrl-C on a real-time run: every process stops cleanly and the report of what the
    # monitor saw is written.
    # A domain of its own, so that its processes can be told from other tests' (same PID space).
    start run "$bin/uavcov" run "$fig9" --mode realtime --rate 5 --domain 77 --out "$dir/report" --no-plots
    wait_line run "^\[monitor\] \[INFO\] \[[0-9.]+\] \[monitor\]: t = " 60 || fail "no progress line from the monitor"
    kill -INT "$pid_run"
    wait_exit "$pid_run" 30; rc=$?
    ((rc == 130)) || fail "uavcov run exited with $rc after SIGINT, expected 130"
    report=$dir/report/report.json
    [[ -f $report ]] || { fail "no report after SIGINT"; exit 1; }
    [[ $(json "$report" "0 < r['observed_to_s'] < 500") == True ]] ||
      fail "report period: $(json "$report" "r['observed_to_s']")"
    pgrep -f -- "--domain 77" >/dev/null && fail "children still running: $(pgrep -af -- "--domain 77")"
    ;;

  monitor-dies)
    # The monitor's process dies in flight (SIGKILL) under `uavcov run`: the launcher starts
    # another on the same --out, which merges the dead one's checkpoint, and the mission flies on.
    # The report covers the mission from tick 0, says that the monitor was restarted and which
    # stretch it lacks, if any, and the run exits 5 when statistics were lost.
    # 300 s at x10: the new monitor has some 25 wall seconds to find the mission. Under a loaded
    # suite one took more than the 7 s a 120 s mission left it (2 s on a quiet machine).
    start run "$bin/uavcov" run "$fig9" --seed 3 --mode realtime --rate 10 --set duration=300 \
      --out "$dir/report" --no-plots
    wait_line run "^\[monitor\] \[INFO\] \[[0-9.]+\] \[monitor\]: t = " 60 || fail "no progress line from the monitor"
    monitor=$(pgrep -P "$pid_run" -x uavcov-monitor)
    [[ -n $monitor ]] || { fail "no uavcov-monitor child of uavcov run"; exit 1; }
    # Every shared-memory port of the run, the killed monitor's too.
    segments_before=$(cd /dev/shm && ls -d fastrtps_port* | grep -v -e '_el$' | sort)
    t_kill=$(date +%s.%N)
    kill -KILL "$monitor"
    wait_line run "resumed from the checkpoint" 30 || fail "the monitor started again did not resume"
    t_resumed=$(date +%s.%N)
    # The new monitor listens on ports of its own: had it reopened the killed one's, Fast DDS 2.9
    # would have recreated them while the world kept writing into the old ones (participant.hpp).
    # A listener holds its ports' fastrtps_port<P>_el lock files open; a sender only maps the
    # segment. (The killed one's segments may be made again by others: a live process deletes
    # a dead listener's segment, and a UAV still sending there recreates it. That is harmless,
    # and it failed an earlier form of this check that compared the segments' inodes.)
    new_monitor=$(pgrep -P "$pid_run" -x uavcov-monitor)
    listening=$(for fd in /proc/"$new_monitor"/fd/*; do readlink "$fd"; done 2>/dev/null |
      sed -n 's|^/dev/shm/\(fastrtps_port[0-9]*\)_el$|\1|p' | sort)
    [[ -n $listening ]] || fail "the new monitor (pid '$new_monitor') listens on no shared-memory port"
    reopened=$(comm -12 <(echo "$segments_before") <(echo "$listening"))
    [[ -z $reopened ]] || fail "the new monitor listens on the ports of a process before it: $reopened"
    wait_exit "$pid_run" 120; rc=$?
    grep -q "uavcov run: starting the monitor again (1 of at most 3)" "$dir/run.log" || fail "no restart said"
    report=$dir/report/report.json
    [[ -f $report ]] || { fail "no report"; exit 1; }
    # The new monitor may get every tick it missed from the writers' histories (real time keeps
    # the last 64 clocks): then the report is whole and the run a success; otherwise exit 5.
    lost=$(json "$report" "r['ticks_missed']")
    if ((lost > 0)); then
      ((rc == 5)) || fail "uavcov run exited with $rc after the monitor's death lost $lost ticks, expected 5"
      grep -q "the monitor missed .* ticks of the world's clock (t = " "$dir/run.log" ||
        fail "the summary does not say what was lost"
    else
      ((rc == 0)) || fail "uavcov run exited with $rc after a restart that lost no tick, expected 0"
    fi
    [[ $(json "$report" "r['counters'].get('monitor_restarts')") == 1 ]] || fail "the report does not say the monitor was restarted"
    [[ $(json "$report" "(r['observed_from_s'], r['observed_to_s'], r['end']['complete'])") == "(0.0, 300.0, True)" ]] ||
      fail "report period or end: $(json "$report" "(r['observed_from_s'], r['observed_to_s'], r['end'])")"
    [[ $(json "$report" "r['ticks_recorded'] + r['ticks_missed']") == 3001 ]] || fail "ticks recorded + missed != 3001"
    # At most one stretch lost, of at most a few wall seconds (x10 real time: 10 mission seconds
    # each).
    [[ $(json "$report" "len(r['missed_tick_ranges']) <= 1 and r['ticks_missed'] * r['dt_s'] <= 60") == True ]] ||
      fail "lost: $(json "$report" "r['missed_tick_ranges']")"
    grep -q "the monitor was restarted 1 time(s)" "$dir/run.log" || fail "the summary does not say the monitor was restarted"
    # On loopback no state the world used goes unheard by the monitors: received >= expected
    # (more: states the world skipped, and the writers' history the new reader got for ticks of
    # the lost stretch; docs/reliability.md).
    short=$(json "$report" "[(k, v['received'], v['expected']) for k, v in r['topics'].items() if k.startswith('uav_state') and v['received'] < v['expected']]")
    [[ $short == "[]" ]] || fail "states used by the world but not received: $short"
    echo "RESULT monitor-dies lost_ticks=$(json "$report" "r['missed_tick_ranges']") restart_s=$(python3 -c "print(round($t_resumed - $t_kill, 2))")" \
      "states_received_expected=$(json "$report" "[(k, v['received'], v['expected']) for k, v in sorted(r['topics'].items()) if k.startswith('uav_state')]")"
    ;;

  *) echo "unknown case $case" >&2; exit 2 ;;
esac

((failures == 0)) && echo "ok   [$case]"
exit $((failures > 0))
