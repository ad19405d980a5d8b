#!/usr/bin/env bash
# DDS Security end to end (docs/security.md). One case per CTest entry, each inside tools/isolated
# (its own network namespace and /dev/shm).
#   security_test.sh CASE BIN_DIR PROJECT_SOURCE_DIR
# Waiting is on the processes' own output lines or on their exit, each bounded by `timeout`;
# nothing sleeps to synchronise. Every check has a control that shows it can fail: what the
# secured bus refuses, the open bus allows.
set -uo pipefail
[[ $# -eq 3 ]] || { echo "usage: $0 CASE BIN_DIR PROJECT_SOURCE_DIR" >&2; exit 2; }
case=$1
bin=$(readlink -f "$2")
src=$(readlink -f "$3")
fig9=$src/scenarios/fig9.yaml
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-security-$case.XXXXXX")
source "$(dirname "${BASH_SOURCE[0]}")/../process_helpers.sh"

# stop NAME: SIGTERM to a background job, and its exit status once it has gone (bounded).
stop() {
  local pid
  eval "pid=\$pid_$1"
  kill -TERM "$pid" 2>/dev/null
  wait_exit "$pid" 20
}

# run NAME ARGS...: a bounded `uavcov run` of fig9 with seed 3, report in $dir/NAME.
run() {
  local name=$1; shift
  timeout 180 "$bin/uavcov" run "$fig9" --seed 3 --out "$dir/$name" -q --no-plots "$@" >"$dir/$name.log" 2>&1 ||
    fail "uavcov run $* ($name) exited with $?"
}


# intruder_counts NAME: "MATCHED SAMPLES FAKE_READERS" from an intruder's last line.
intruder_counts() {
  sed -n -E 's/^intruder: matched ([0-9]+) samples ([0-9]+) fake_readers ([0-9]+).*/\1 \2 \3/p' "$dir/$1.log"
}

case $case in
  certs)
    # The files are made, with private modes; a second call keeps them; a broken one is remade;
    # --force remakes all; bad input is one clear error.
    certs=$dir/certs
    "$bin/uavcov" certs "$certs" --uavs 2 >"$dir/first.log" 2>&1 || fail "uavcov certs exited with $?"
    grep -q "new CA, 4 identities made, 0 kept" "$dir/first.log" || fail "first call: $(cat "$dir/first.log")"
    for f in ca.pem ca.key governance.p7s world.pem world.key world.permissions.p7s \
             monitor.pem monitor.key monitor.permissions.p7s uav1.pem uav1.key uav2.permissions.p7s; do
      [[ -f $certs/$f ]] || fail "missing $f"
    done
    for key in "$certs"/*.key; do
      [[ $(stat -c %a "$key") == 600 ]] || fail "$key has mode $(stat -c %a "$key")"
    done
    [[ $(stat -c %a "$certs") == 700 ]] || fail "the folder has mode $(stat -c %a "$certs")"
    openssl verify -CAfile "$certs/ca.pem" "$certs/uav2.pem" >/dev/null || fail "uav2.pem not signed by ca.pem"
    openssl smime -verify -text -in "$certs/world.permissions.p7s" -CAfile "$certs/ca.pem" -purpose any \
      2>/dev/null | grep -q "<topic>uavcov/clock</topic>" || fail "world's permissions do not verify or lack the clock"
    if openssl smime -verify -text -in "$certs/uav1.permissions.p7s" -CAfile "$certs/ca.pem" -purpose any \
         2>/dev/null | sed -n '/<publish>/,/<\/publish>/p' | grep -q clock; then
      fail "uav1 may publish the clock (which carries the camera frames)"
    fi
    # The governance: whole messages encrypted; a second, per-writer payload key for the topics
    # some identity may not read (the truth: the UAVs; the beliefs: the world), in rules that
    # come before the catch-all (Fast DDS applies the first matching rule).
    openssl smime -verify -text -in "$certs/governance.p7s" -CAfile "$certs/ca.pem" -purpose any \
      2>/dev/null >"$dir/governance.xml" || fail "the governance does not verify"
    grep -q "<rtps_protection_kind>ENCRYPT</rtps_protection_kind>" "$dir/governance.xml" ||
      fail "the governance does not encrypt whole RTPS messages"
    rules=$(sed -n -E 's/.*<(topic_expression|data_protection_kind)>(.*)<.*/\2/p' "$dir/governance.xml" |
            paste -sd ' ' | sed -E 's/([^ ]+) ([^ ]+) ?/\1=\2 /g')
    expected="uavcov/team_belief=ENCRYPT uavcov/target_truth=ENCRYPT rt/uavcov/team_belief=ENCRYPT"
    expected+=" rt/uavcov/target_truth=ENCRYPT uavcov/*=NONE rt/uavcov/*=NONE "
    [[ $rules == "$expected" ]] || fail "governance topic rules: '$rules', expected '$expected'"
    before=$(sha256sum "$certs/world.pem")
    "$bin/uavcov" certs "$certs" --uavs 3 >"$dir/second.log" 2>&1 || fail "second call exited with $?"
    grep -q ": 1 identities made, 4 kept" "$dir/second.log" || fail "second call: $(cat "$dir/second.log")"
    [[ $(sha256sum "$certs/world.pem") == "$before" ]] || fail "a valid world.pem was remade"
    echo garbage >"$certs/uav1.pem"
    "$bin/uavcov" certs "$certs" --uavs 3 >"$dir/third.log" 2>&1 || fail "third call exited with $?"
    grep -q ": 1 identities made, 4 kept" "$dir/third.log" || fail "broken uav1.pem: $(cat "$dir/third.log")"
    "$bin/uavcov" certs "$certs" --uavs 3 --force >"$dir/force.log" 2>&1 || fail "--force exited with $?"
    grep -q "new CA, 5 identities made" "$dir/force.log" || fail "--force: $(cat "$dir/force.log")"
    [[ $(sha256sum "$certs/world.pem") != "$before" ]] || fail "--force kept world.pem"
    "$bin/uavcov" certs "$certs" >"$dir/bad.log" 2>&1
    [[ $? == 2 ]] || fail "no --uavs: exit status not 2"
    # A process with a missing identity fails before it flies, with one clear line.
    "$bin/uavcov-uav" --id 7 --security "$certs" >"$dir/uav7.log" 2>&1
    status=$?
    [[ $status != 0 ]] || fail "uavcov-uav with no uav7 files exited 0"
    grep -q "no readable uav7.pem" "$dir/uav7.log" || fail "uav7: $(cat "$dir/uav7.log")"
    # A certificate from another CA is refused by DDS Security itself, not just by file checks.
    "$bin/uavcov" certs "$dir/other" --uavs 1 >/dev/null 2>&1 || fail "second CA not made"
    cp "$dir/other/uav1.pem" "$dir/other/uav1.key" "$certs/"
    timeout 30 "$bin/uavcov-uav" --id 1 --security "$certs" >"$dir/uav1.log" 2>&1
    status=$?
    [[ $status != 0 && $status != 124 ]] || fail "uavcov-uav with a foreign certificate: exit $status"
    grep -q "DDS Security refused the identity 'uav1'" "$dir/uav1.log" || fail "foreign uav1: $(tail -3 "$dir/uav1.log")"
    ;;

  same-report)
    # A secured lockstep mission flies exactly as the in-process reference and the open run.
    "$bin/uavcov" sim "$fig9" --seed 3 --out "$dir/sim" -q --no-plots >/dev/null || fail "uavcov sim failed"
    run open
    run secure --secure
    [[ -f $dir/secure/certs/ca.pem ]] || fail "--secure made no certificates in <out>/certs"
    same_files "$dir/sim" "$dir/secure" visits.csv gaps.csv trajectories.csv
    same_files "$dir/open" "$dir/secure" visits.csv gaps.csv trajectories.csv
    # Reused, not remade, by a second secured run into another folder.
    before=$(sha256sum "$dir/secure/certs/ca.pem")
    run again --secure --certs "$dir/secure/certs"
    [[ $(sha256sum "$dir/secure/certs/ca.pem") == "$before" ]] || fail "the CA was remade"
    same_files "$dir/sim" "$dir/again" visits.csv
    ;;

  intruders)
    # Control: on an open bus the intruder discovers the team, reads its topics and its fake
    # clock writer (camera frames travel in the clock) matches the UAVs' readers.
    start open_intruder "$bin/uavcov-intruder" --inject --wait 170
    wait_line open_intruder "^intruder: ready" 30 || fail "open intruder not ready"
    run open
    stop open_intruder
    read -r matched samples fake <<<"$(intruder_counts open_intruder)"
    ((${matched:-0} > 0 && ${samples:-0} > 0 && ${fake:-0} > 0)) ||
      fail "control: the intruder on an open bus got matched=$matched samples=$samples fake=$fake"
    # Secured: one intruder with no certificate, one with a world identity from another CA.
    "$bin/uavcov" certs "$dir/team" --uavs 2 >/dev/null 2>&1 || fail "team certificates not made"
    "$bin/uavcov" certs "$dir/other" --uavs 2 >/dev/null 2>&1 || fail "foreign certificates not made"
    start anonymous "$bin/uavcov-intruder" --inject --wait 170
    start foreign "$bin/uavcov-intruder" --inject --wait 170 --security "$dir/other" --as world
    wait_line anonymous "^intruder: ready" 30 || fail "anonymous intruder not ready"
    wait_line foreign "^intruder: ready" 30 || fail "foreign intruder not ready"
    run secure --secure --certs "$dir/team"
    stop anonymous
    stop foreign
    for who in anonymous foreign; do
      read -r matched samples fake <<<"$(intruder_counts $who)"
      [[ -n ${matched:-} ]] || fail "$who printed no counts"
      [[ ${matched:-x} == 0 && ${samples:-x} == 0 && ${fake:-x} == 0 ]] ||
        fail "$who on the secured bus: matched=$matched samples=$samples fake_readers=$fake"
      grep -Eq "published [1-9]" "$dir/$who.log" || fail "$who published no fake frame"
    done
    # Its fake camera frames reached no UAV: the report is the reference's.
    "$bin/uavcov" sim "$fig9" --seed 3 --out "$dir/sim" -q --no-plots >/dev/null || fail "uavcov sim failed"
    same_files "$dir/sim" "$dir/secure" visits.csv gaps.csv trajectories.csv
    ;;

  refused-writer)
    # Camera frames travel inside the clock sample: a UAV writing camera data is a UAV writing
    # the clock.
    certs=$dir/certs
    "$bin/uavcov" certs "$certs" --uavs 1 >/dev/null 2>&1 || fail "certificates not made"
    timeout 30 "$bin/uavcov-intruder" --security "$certs" --as uav1 --write clock >"$dir/uav1.log" 2>&1
    status=$?
    [[ $status == 4 ]] || fail "a uav1 clock (camera) writer: exit $status, not 4 (refused)"
    grep -q "refused: cannot create a writer on uavcov/clock" "$dir/uav1.log" || fail "uav1: $(cat "$dir/uav1.log")"
    timeout 30 "$bin/uavcov-intruder" --security "$certs" --as monitor --write uav_state >"$dir/monitor.log" 2>&1
    status=$?
    [[ $status == 4 ]] || fail "a monitor uav_state writer: exit $status, not 4 (refused)"
    # Controls: what the permissions allow is created.
    timeout 30 "$bin/uavcov-intruder" --security "$certs" --as world --write clock >"$dir/world.log" 2>&1 ||
      fail "a world clock writer: exit $? ($(cat "$dir/world.log"))"
    timeout 30 "$bin/uavcov-intruder" --security "$certs" --as uav1 --write uav_state >"$dir/uav1state.log" 2>&1 ||
      fail "a uav1 uav_state writer: exit $? ($(cat "$dir/uav1state.log"))"
    ;;

  capture)
    # Over UDP on loopback (shared memory would bypass lo), the mission's name travels in the
    # mission sample: in clear on an open bus, nowhere in the bytes on a secured one.
    marker=SecretMarker$RANDOM$RANDOM
    command -v tshark >/dev/null || { fail "tshark is not installed"; exit 1; }
    for mode in open secure; do
      extra=()
      [[ $mode == secure ]] && extra=(--secure)
      start "tshark_$mode" tshark -n -i lo -w "$dir/$mode.pcap"
      wait_line "tshark_$mode" "Capturing on" 30 || fail "tshark did not start ($mode)"
      run "$mode" --transport udp --set "name=$marker" "${extra[@]}"
      stop "tshark_$mode" >/dev/null
      size=$(stat -c %s "$dir/$mode.pcap" 2>/dev/null || echo 0)
      ((size > 100000)) || fail "the $mode capture holds only $size bytes"
      hits=$(grep -a -c "$marker" "$dir/$mode.pcap")
      case $mode in
        open) ((hits > 0)) || fail "control: the marker is not in the open capture" ;;
        secure) ((hits == 0)) || fail "the marker is in the secured capture ($hits packets)" ;;
      esac
      rtps=$(tshark -n -r "$dir/$mode.pcap" -Y rtps 2>/dev/null | wc -l)
      ((rtps > 100)) || fail "the $mode capture holds only $rtps RTPS packets"
      # Secured, no data, heartbeat, acknowledgement or gap travels in clear: every message is
      # encrypted whole (SRTPS_PREFIX), but for the participant announcements (SPDP, writer
      # 0x000100c2) and the authentication handshake (stateless, 0x000201c3), which come before
      # any key, and the key exchange, whose submessages are encrypted (SEC_PREFIX). Open, the
      # control: every data message is in clear.
      clear=$(tshark -n -r "$dir/$mode.pcap" -Y 'rtps.sm.id in {0x06, 0x07, 0x08, 0x12, 0x13, 0x15, 0x16}
        && !(rtps.sm.wrEntityId in {0x000100c2, 0x000201c3})' 2>/dev/null | wc -l)
      case $mode in
        open) ((clear > 1000)) || fail "control: only $clear RTPS packets in clear in the open capture" ;;
        secure) ((clear == 0)) || fail "$clear RTPS packets with submessages in clear in the secured capture" ;;
      esac
      echo "[$case] $mode capture: $size bytes, $rtps RTPS packets ($clear in clear)," \
        "marker found on $hits lines of the file"
    done
    ;;

  liar)
    # A participant holding a valid UAV certificate (uav1's) sends the well-formed lies of issue 21
    # during a real-time mission: far-future ticks, forged poses under another UAV's id, ids
    # outside the roster, every target "seen" at the mission's end, a 'finished' clock. Secured,
    # the states and beliefs it writes for any id but 1 are dropped at the edge (their writer's
    # GUID does not come from that UAV's certificate, or, for ids outside the roster, by the
    # wire's validation before that); its own id's lies are dropped by the
    # receivers' plausibility checks; its clock writer is refused. Control: the same liar on the
    # open bus, where only the plausibility checks stand. Either way the team, the end and the
    # coverage are those of a mission without it, and the report counts the drops by reason.
    "$bin/uavcov" certs "$dir/certs" --uavs 2 >/dev/null 2>&1 || fail "certificates not made"
    for mode in secure open; do
      bus=(); liar=()
      [[ $mode == secure ]] && { bus=(--secure --certs "$dir/certs"); liar=(--security "$dir/certs" --as uav1); }
      start "run_$mode" timeout 180 "$bin/uavcov" run "$fig9" --seed 3 --mode realtime --rate 10 \
        --set duration=60 --out "$dir/$mode" --no-plots "${bus[@]}"
      wait_line "run_$mode" "\[world\]: flying" 60 || fail "$mode: the mission did not start"
      timeout 60 "$bin/uavcov-inject" --lies --seconds 4 "${liar[@]}" >"$dir/liar_$mode.log" 2>&1 ||
        fail "$mode: the liar failed ($?)"
      eval "pid=\$pid_run_$mode"
      wait_exit "$pid" 150 || fail "$mode: uavcov run exited badly (the mission must be unaffected)"
      grep -Eq "wrote [1-9][0-9]* lies" "$dir/liar_$mode.log" || fail "$mode: the liar wrote nothing"
      r=$dir/$mode/report.json
      [[ -f $r ]] || { fail "$mode: no report"; continue; }
      [[ $(json "$r" "r['end']['complete'] and r['team_changes'] == []") == True ]] ||
        fail "$mode: the team or the end changed: $(json "$r" "(r['end'], r['team_changes'])")"
      [[ $(json "$r" "all(t['visits'] > 0 for t in r['targets']) and 0 < r['max_revisit_s'] < 60") == True ]] ||
        fail "$mode: coverage suffered: tau $(json "$r" "r['max_revisit_s']")"
      # count RECEIVER REASON: how many the report says RECEIVER dropped for REASON (0 if none).
      count() { json "$r" "r.get('dropped', {}).get('$1', {}).get(\"$2\", 0)"; }
      certified=$(count world "malformed: id not its writer's certificate")
      # Ids outside the roster: the wire's validation knows the roster, the nodes check it again.
      roster=$(($(count world "malformed: unknown UAV id") + $(count world "id outside the roster")))
      held=$(count world "id held by another writer")
      echo "[$case] $mode: the world dropped $certified (certificate), $roster (outside the roster), $held (another writer)"
      # The liar's own id (and, open, any id a roster UAV flies) is held by the true UAV's writer.
      ((held > 0)) || fail "$mode: no lie dropped as an id held by another writer: $(json "$r" "r.get('dropped')")"
      if [[ $mode == secure ]]; then
        ((certified > 0)) || fail "secure: uav1's certificate wrote other ids unchecked: $(json "$r" "r.get('dropped')")"
        grep -q "cannot create a writer on uavcov/clock" "$dir/liar_$mode.log" ||
          fail "secure: uav1's certificate wrote the clock: $(cat "$dir/liar_$mode.log")"
      else
        ((certified == 0 && roster > 0)) ||
          fail "open: expected drops outside the roster and of held ids only: $(json "$r" "r.get('dropped')")"
        grep -Eq "and [1-9][0-9]* 'finished' clocks" "$dir/liar_$mode.log" || fail "open: no 'finished' clock written"
        (($(count monitor "not from the mission's world") + $(count uav1 "not from the mission's world") > 0)) ||
          fail "open: the 'finished' clocks were not dropped as not from the world: $(json "$r" "r.get('dropped')")"
      fi
    done
    ;;

  liar-first)
    # Before UAV 2 has started, a participant holding uav1's valid certificate announces UAV 2 at
    # its roster start pose at tick 0: a state every plausibility check accepts, and the first
    # writer of an id holds it. Secured, the world never takes it for UAV 2 (its GUID does not
    # come from uav2's certificate); open (the control), the world takes the liar for UAV 2.
    "$bin/uavcov" certs "$dir/certs" --uavs 2 >/dev/null 2>&1 || fail "certificates not made"
    for mode in secure open; do
      sec=(); as=()
      [[ $mode == secure ]] && { sec=(--security "$dir/certs"); as=(--as uav1); }
      start "world_$mode" "$bin/uavcov-world" "$fig9" --mode realtime --rate 10 --set duration=30 \
        --start-timeout 60 "${sec[@]}"
      start "uav1_$mode" "$bin/uavcov-uav" --id 1 "${sec[@]}"
      wait_line "world_$mode" "UAV 1 joined" 30 || fail "$mode: UAV 1 did not join"
      timeout 30 "$bin/uavcov-inject" --lies --seconds 5 "${sec[@]}" "${as[@]}" >"$dir/liar_$mode.log" 2>&1 ||
        fail "$mode: the liar failed ($?)"
      grep -Eq "wrote [1-9][0-9]* lies" "$dir/liar_$mode.log" || fail "$mode: the liar wrote nothing"
      if [[ $mode == secure ]]; then
        ! grep -q "UAV 2 joined" "$dir/world_$mode.log" || fail "secure: the world took uav1's certificate for UAV 2"
        ! grep -q "teammate 2 joined" "$dir/uav1_$mode.log" || fail "secure: UAV 1 took uav1's certificate for UAV 2"
        # (Each reader tells its first few drops, whichever lie came first.)
        cat "$dir/world_$mode.log" "$dir/uav1_$mode.log" | grep -q "id not its writer's certificate" ||
          fail "secure: neither the world nor UAV 1 said why it dropped the liar's UAV 2"
      else
        grep -q "UAV 2 joined" "$dir/world_$mode.log" || fail "control: on the open bus the liar did not pass for UAV 2"
      fi
      stop "world_$mode" >/dev/null
      stop "uav1_$mode" >/dev/null
    done
    ;;

  *) echo "unknown case $case" >&2; exit 2 ;;
esac

((failures == 0)) && echo "PASS [$case]"
exit $((failures > 0))
