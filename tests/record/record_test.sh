#!/usr/bin/env bash
# Record and replay (docs/recording.md): real uavcov processes over Fast DDS, the monitor
# recording (--record), and the field's own readers from npm reading what came out. One case per
# CTest entry:
#   lockstep   a figure 9 lockstep run recorded; replayed to the same report, byte for byte; bad
#              recordings refused. Leaves the recording and its run's report in WORK/lockstep.
#   readers    WORK/lockstep's recording read by @mcap/core and decoded by
#              @foxglove/omgidl-serialization, its poses equal to trajectories.csv (from WORK/node;
#              exit 77, a skip, when the npm case could not install them)
#   lossy      a real-time run over a lossy network of namespaces, recorded and replayed to the
#              same report, losses included
#   foxglove   the monitor's live view (--foxglove), received by @foxglove/ws-protocol's client
#              while a lockstep mission flies, against the run's report (exit 77 as readers)
#   npm        not a check: installs the npm packages (npm_setup.sh) for readers and foxglove
#   record_test.sh CASE BIN_DIR PROJECT_SOURCE_DIR WORK_DIR
# lockstep and foxglove run inside tools/isolated; lossy makes its own namespaces (tests/net).
# Waits are on log lines or process exits, each bounded by `timeout`.
set -uo pipefail
[[ $# -eq 4 ]] || { echo "usage: $0 CASE BIN_DIR PROJECT_SOURCE_DIR WORK_DIR" >&2; exit 2; }
case=$1
bin=$(readlink -f "$2")
src=$(readlink -f "$3")
mkdir -p "$4"
work=$(readlink -f "$4")
here=$(dirname "$(readlink -f "$0")")
fig9=$src/scenarios/fig9.yaml
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-record-$case.XXXXXX")
source "$src/tests/process_helpers.sh"

# The files of a report folder that the replay must write as the live monitor did.
report_files=(visits.csv gaps.csv losses.csv trajectories.csv report.json report.md)

# The npm packages record_npm_setup installed into WORK/node, or a skip (exit 77) saying why not.
npm_packages() {
  if [[ ! -d $work/node/node_modules/@mcap/core ]] || ! command -v node >/dev/null ||
     ! cmp -s "$here/package-lock.json" "$work/node/package-lock.json"; then
    echo "SKIP [$case]: the npm packages of package-lock.json are not in $work/node" \
      "(record_npm_setup installs them when npm and its registry are reachable; it says why not)"
    exit 77
  fi
  export NODE_PATH=$work/node/node_modules
}

case $case in
  lockstep)
    "$bin/uavcov" sim "$fig9" --seed 3 --out "$dir/sim" -q --no-plots >/dev/null || fail "uavcov sim failed"
    timeout 120 "$bin/uavcov" run "$fig9" --seed 3 --barrier-timeout 20 --record "$dir/fig9.mcap" \
      --out "$dir/live" -q --no-plots >"$dir/run.log" 2>&1 || fail "uavcov run --record exited with $?"
    # Recording changes nothing: the run still equals the in-process one.
    same_files "$dir/sim" "$dir/live" visits.csv gaps.csv trajectories.csv
    timeout 120 "$bin/uavcov" replay "$dir/fig9.mcap" --out "$dir/replay" -q --no-plots \
      >"$dir/replay.log" 2>&1 || fail "uavcov replay exited with $?"
    same_files "$dir/live" "$dir/replay" "${report_files[@]}"
    # Bad recordings: one clear error naming the file, exit 2, no report.
    head -c 5000 "$dir/fig9.mcap" >"$dir/cut.mcap"
    echo "not a recording" >"$dir/text.mcap"
    for bad in cut text missing; do
      timeout 60 "$bin/uavcov" replay "$dir/$bad.mcap" --out "$dir/bad-$bad" -q --no-plots >"$dir/bad-$bad.log" 2>&1
      rc=$?
      ((rc == 2)) || fail "replay of $bad.mcap exited with $rc, expected 2"
      grep -q "$bad.mcap" "$dir/bad-$bad.log" || fail "replay of $bad.mcap: no error naming the file: $(cat "$dir/bad-$bad.log")"
      [[ ! -e $dir/bad-$bad ]] || fail "replay of $bad.mcap wrote a report"
    done
    # A recording that cannot be made stops the monitor before it joins the bus.
    timeout 30 "$bin/uavcov-monitor" --record "$dir/no/such/folder/x.mcap" >"$dir/nofolder.log" 2>&1
    rc=$?
    ((rc == 2)) || fail "the monitor with an unwritable --record exited with $rc, expected 2"
    grep -q -- "--record" "$dir/nofolder.log" || fail "no clear error for an unwritable --record: $(cat "$dir/nofolder.log")"
    # For the readers case.
    if ((failures == 0)); then
      rm -rf "$work/lockstep" && mkdir -p "$work/lockstep" &&
        cp "$dir/fig9.mcap" "$work/lockstep/" && cp -r "$dir/live" "$work/lockstep/live" ||
        fail "could not keep the recording in $work/lockstep"
    fi
    ;;

  npm)
    # Not a check of uavcov: the set-up of the cases that use the npm readers. When npm or its
    # registry is out of reach it says so and those cases skip (exit 77).
    if ! command -v npm >/dev/null; then
      echo "record_npm_setup: npm is not installed (tools/setup.sh installs it): the npm cases will be skipped"
      exit 0
    fi
    if ! bash "$here/npm_setup.sh" "$work/node" >"$dir/npm.log" 2>&1; then
      echo "record_npm_setup: the npm packages could not be installed (is the npm registry reachable?);" \
        "the npm cases will be skipped:"
      tail -n 5 "$dir/npm.log"
      rm -rf "$work/node/node_modules"
      exit 0
    fi
    cat "$dir/npm.log"
    ;;

  readers)
    [[ -f $work/lockstep/fig9.mcap ]] || { fail "no recording in $work/lockstep (record_lockstep makes it)"; exit 1; }
    npm_packages
    node "$here/check_recording.js" "$work/lockstep/fig9.mcap" "$work/lockstep/live" uavcov/mission \
      uavcov/terrain uavcov/clock uavcov/target_truth uavcov/team_belief >"$dir/check.log" 2>&1 ||
      fail "the npm readers refused the recording: $(cat "$dir/check.log")"
    cat "$dir/check.log"
    ;;

  lossy)
    # World and monitor on one host, each UAV on its own; 35 % of what the UAVs send is lost on
    # its way to the world's host and to the other UAV. Real time, so that losses stay lost.
    source "$src/tests/net/netns.sh"
    trap 'net_down; cleanup' EXIT
    net_up world uav1 uav2 || { fail "namespaces"; exit 1; }
    for from in uav1 uav2; do loss world "$from" 35 || fail "loss rule on world"; done
    loss uav1 uav2 35 && loss uav2 uav1 35 || fail "loss rules between the UAVs"
    for i in 1 2; do
      on "uav$i" "$bin/uavcov-uav" --id "$i" --transport udp >"$dir/uav$i.log" 2>&1 &
      pids+=($!)
    done
    on world "$bin/uavcov-monitor" --transport udp --out "$dir/live" --record "$dir/lossy.mcap" \
      >"$dir/monitor.log" 2>&1 &
    pid_monitor=$!; pids+=($!)
    on world "$bin/uavcov-world" "$fig9" --seed 3 --transport udp --mode realtime --rate 10 \
      --set duration=120 --start-timeout 60 >"$dir/world.log" 2>&1 &
    pid_world=$!; pids+=($!)
    wait_exit "$pid_world" 120; rc=$?
    ((rc == 0)) || fail "the world exited with $rc"
    wait_exit "$pid_monitor" 60; rc=$?
    ((rc == 0)) || fail "the monitor exited with $rc"
    drops=$(dropped world)
    ((drops > 0)) || fail "the loss rules dropped nothing: the case tests no loss"
    timeout 120 "$bin/uavcov" replay "$dir/lossy.mcap" --out "$dir/replay" -q --no-plots \
      >"$dir/replay.log" 2>&1 || fail "uavcov replay exited with $?"
    same_files "$dir/live" "$dir/replay" visits.csv gaps.csv losses.csv trajectories.csv
    # The reports too, but for the monitor's wall time: in real time the live monitor's last
    # clock reading can fall a millisecond after the last recorded event (seen once in 3 suite
    # runs under -j2; open in the issue 17 note), which only the wall-time counter shows.
    for f in report.json report.md; do
      diff <(grep -v wall_time_s "$dir/live/$f") <(grep -v wall_time_s "$dir/replay/$f") >/dev/null ||
        fail "$f differs between live and replay beyond the wall time"
    done
    r=$dir/live/report.json
    [[ -f $r ]] && echo "RESULT dropped_packets=$drops" \
      "uav_states=$(json "$r" "'%d/%d' % (r['topics']['uav_state']['received'], r['topics']['uav_state']['expected'])")" \
      "ticks_missed=$(json "$r" "r['ticks_missed']")"
    ;;

  foxglove)
    npm_packages
    # The monitor alone first, its live view on the protocol's usual port; a client connects and
    # subscribes; then the mission flies (lockstep) and the client takes what comes until the
    # monitor closes the connection.
    start monitor "$bin/uavcov-monitor" --foxglove 8765 --out "$dir/report"
    wait_line monitor "live view on ws://127.0.0.1:8765" 30 || fail "the monitor did not serve its live view"
    # On loopback only, by default.
    ss -Hltn "sport = :8765" | grep -q "127.0.0.1:8765" || fail "not listening on 127.0.0.1:8765: $(ss -Hltn)"
    start client node "$here/foxglove_client.js" ws://127.0.0.1:8765 "$dir/received.jsonl" 150
    wait_line client "subscribed 4 channels" 30 || fail "the client did not subscribe"
    start uav1 "$bin/uavcov-uav" --id 1
    start uav2 "$bin/uavcov-uav" --id 2
    start world "$bin/uavcov-world" "$fig9" --seed 3 --barrier-timeout 20 --set duration=200
    wait_exit "$pid_world" 120; rc=$?
    ((rc == 0)) || fail "the world exited with $rc"
    wait_exit "$pid_monitor" 60; rc=$?
    ((rc == 0)) || fail "the monitor exited with $rc"
    wait_exit "$pid_client" 30; rc=$?
    ((rc == 0)) || fail "the client exited with $rc: $(cat "$dir/client.log")"
    node "$here/check_live_view.js" "$dir/received.jsonl" "$dir/report" >"$dir/check.log" 2>&1 ||
      fail "the live view does not match the run: $(cat "$dir/check.log")"
    cat "$dir/check.log"
    ;;

  *) echo "unknown case $case" >&2; exit 2 ;;
esac

((failures == 0)) && echo "ok   [$case]"
exit $((failures > 0))
