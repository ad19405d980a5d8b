#!/usr/bin/env bash
# Another DDS vendor on a uavcov team's bus: Eclipse Cyclone DDS (uavcov-cyclone, built from our
# IDL by Cyclone's idlc) with the QoS docs/interop.md names. One case per CTest entry, each inside
# tools/isolated (its own network namespace, lo with multicast for Cyclone's discovery).
#   cyclone_test.sh CASE BIN_DIR PROJECT_SOURCE_DIR
#   cyclone-reads     Cyclone reads every UAV state of a running mission, the same poses the
#                     monitor recorded
#   ros2-names        the same under --ros2-names, Cyclone using ROS 2's topic and type names
#   cyclone-writes    Cyclone flies UAV 2 of a lockstep mission: the world waits for it at every
#                     tick, relays it to the team, and the monitor reports the distance it flew
#   cyclone-teammate  in real time, UAV 1 takes Cyclone's UAV 2 as a teammate
# Waits are on log lines or exits, each bounded by `timeout`; nothing sleeps to synchronise.
set -uo pipefail
[[ $# -eq 3 ]] || { echo "usage: $0 CASE BIN_DIR PROJECT_SOURCE_DIR" >&2; exit 2; }
case=$1
bin=$(readlink -f "$2")
src=$(readlink -f "$3")
fig9=$src/scenarios/fig9.yaml
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-interop-$case.XXXXXX")
source "$(dirname "${BASH_SOURCE[0]}")/../process_helpers.sh"

# expect_exit NAME SECONDS: NAME's background job ends with 0 within SECONDS.
expect_exit() {
  local pid_var=pid_$1 rc
  wait_exit "${!pid_var}" "$2"
  rc=$?
  ((rc == 0)) || fail "$1 exited with $rc"
}

# Every state Cyclone read is the pose the monitor recorded for that UAV and tick (to the CSV's
# 4 decimals), for at least 20 ticks of each UAV, all of one mission.
expect_states_match() {
  python3 - "$dir/states.csv" "$dir/report/trajectories.csv" <<'PY' || fail "Cyclone's UAV states do not match the report"
import csv, sys
states = list(csv.DictReader(open(sys.argv[1])))
recorded = {}
for row in csv.DictReader(open(sys.argv[2])):
    if row["entity"] == "uav":
        recorded[(int(row["id"]), round(float(row["time_s"]), 3))] = (float(row["x_m"]), float(row["y_m"]))
missions = {s["mission_id"] for s in states}
if len(missions) != 1:
    sys.exit(f"states of {len(missions)} missions: {missions}")
matched, wrong = {}, []
for s in states:
    key = (int(s["uav"]), round(float(s["time_s"]), 3))
    if key not in recorded:
        continue
    x, y = recorded[key]
    if abs(float(s["x_m"]) - x) > 6e-5 or abs(float(s["y_m"]) - y) > 6e-5:
        wrong.append((key, (s["x_m"], s["y_m"]), (x, y)))
    matched[key[0]] = matched.get(key[0], 0) + 1
print(f"{len(states)} states read, matched per UAV {matched}, {len(wrong)} wrong")
if wrong:
    sys.exit(f"wrong poses: {wrong[:3]}")
if sorted(matched) != [1, 2] or min(matched.values()) < 20:
    sys.exit("too few states matched")
PY
}

case $case in
  cyclone-reads | ros2-names)
    names=(); [[ $case == ros2-names ]] && names=(--ros2-names)
    start cyclone "$bin/uavcov-cyclone" read --out "$dir/states.csv" --seconds 150 "${names[@]}"
    wait_line cyclone "^cyclone: ready" 30 || fail "Cyclone's reader did not start"
    start uav1 "$bin/uavcov-uav" --id 1 --id-check 0 "${names[@]}"
    start uav2 "$bin/uavcov-uav" --id 2 --id-check 0 "${names[@]}"
    # The world waits for a monitor before tick 0; the monitor starts once Cyclone has the
    # mission, so Cyclone has discovered the world before the mission flies (a lockstep mission
    # is over in about a second: Cyclone could otherwise find the world after its end).
    start world "$bin/uavcov-world" "$fig9" --seed 3 --set duration=100 --barrier-timeout 20 \
      --monitor-wait 60 "${names[@]}"
    wait_line cyclone "^cyclone: mission fig9-" 60 || fail "Cyclone did not read the mission"
    # and both UAVs' state writers (once only UAV 2's were read: UAV 1's matched too late)
    wait_line cyclone "^cyclone: 2 state writers matched" 60 || fail "Cyclone did not match both UAVs' state writers"
    start monitor "$bin/uavcov-monitor" --out "$dir/report" --no-summary "${names[@]}"
    expect_exit world 150
    expect_exit cyclone 30
    expect_exit monitor 60
    expect_exit uav1 30
    expect_exit uav2 30
    expect_states_match
    ;;

  cyclone-writes)
    start monitor "$bin/uavcov-monitor" --out "$dir/report" --no-summary
    start uav1 "$bin/uavcov-uav" --id 1 --id-check 0
    start cyclone "$bin/uavcov-cyclone" uav --id 2 --speed 0.5 --seconds 150
    wait_line cyclone "^cyclone: ready" 30 || fail "Cyclone's UAV did not start"
    start world "$bin/uavcov-world" "$fig9" --seed 3 --set duration=60 --barrier-timeout 20 \
      --start-timeout 60
    expect_exit world 150
    expect_exit cyclone 30
    expect_exit monitor 60
    expect_exit uav1 30
    grep -q "UAV 2 joined" "$dir/world.log" || fail "the world did not take Cyclone's UAV 2 into the team"
    grep -q "UAV 2 lost" "$dir/world.log" && fail "the world lost Cyclone's UAV 2"
    # The barrier never went on without it, and it answered (and was relayed) at every tick.
    line=$(grep -o "\[world\]: [0-9]* ticks in .*, [0-9]* barrier timeouts" "$dir/world.log")
    [[ $line =~ \[world\]:\ ([0-9]+)\ ticks.*,\ ([0-9]+)\ barrier ]] || fail "no tick count from the world"
    ticks=${BASH_REMATCH[1]:-0}
    [[ ${BASH_REMATCH[2]:-x} == 0 ]] || fail "barrier timeouts: $line"
    grep -q "^cyclone: UAV 2 answered $ticks ticks, relayed by the world in $ticks clocks, to the mission's end" \
      "$dir/cyclone.log" || fail "Cyclone's UAV did not answer every one of $ticks ticks: $(tail -1 "$dir/cyclone.log")"
    # The monitor's ground truth has it flying its circle: 0.5 m/s for 60 s.
    distance=$(json "$dir/report/report.json" "[u['distance_m'] for u in r['uavs'] if u['id'] == 2][0]")
    python3 -c "import sys; sys.exit(not abs(float(sys.argv[1]) - 30.0) <= 0.3)" "$distance" ||
      fail "UAV 2 flew $distance m in the report, 30 m expected"
    ;;

  cyclone-teammate)
    start monitor "$bin/uavcov-monitor" --out "$dir/report" --no-summary
    start uav1 "$bin/uavcov-uav" --id 1 --id-check 0
    start cyclone "$bin/uavcov-cyclone" uav --id 2 --speed 0.5 --seconds 150
    wait_line cyclone "^cyclone: ready" 30 || fail "Cyclone's UAV did not start"
    start world "$bin/uavcov-world" "$fig9" --seed 3 --set duration=40 --mode realtime --rate 8 \
      --start-timeout 60
    wait_line uav1 "teammate 2 joined" 60 || fail "UAV 1 did not take Cyclone's UAV 2 as a teammate"
    expect_exit world 150
    expect_exit cyclone 30
    expect_exit monitor 60
    expect_exit uav1 30
    grep -q "teammate 2 lost" "$dir/uav1.log" && fail "UAV 1 lost Cyclone's UAV 2 during the mission"
    grep -q "UAV 2 lost" "$dir/world.log" && fail "the world lost Cyclone's UAV 2"
    ;;

  *)
    echo "unknown case $case" >&2
    exit 2
    ;;
esac
((failures == 0)) && echo "PASS [$case]"
exit $((failures > 0))
