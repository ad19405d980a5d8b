#!/usr/bin/env bash
# A mission across "hosts" with no multicast: discovery only through a `fastdds discovery`
# server. Hosts are network namespaces joined by veth links to a bridge in a namespace of its
# own: "ground" runs the server, the world and the monitor; one namespace per UAV. Every
# namespace drops all multicast (nftables), so only the server can introduce the participants.
# Lockstep, so the report must equal `uavcov sim` to the byte.
#   discovery_server_test.sh BIN_DIR PROJECT_SOURCE_DIR     (root: it makes namespaces)
set -uo pipefail
[[ $# -eq 2 ]] || { echo "usage: $0 BIN_DIR PROJECT_SOURCE_DIR" >&2; exit 2; }
bin=$(readlink -f "$1")
src=$(readlink -f "$2")
fig9=$src/scenarios/fig9.yaml
tag=ds$$                      # namespace names unique to this run
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-discovery.XXXXXX")
hosts=(ground uav1 uav2)
set -m  # each background job in its own process group: cleanup stops the whole chain
pids=()
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

cleanup() {
  # By group: a job's pid is the subshell of in_host, and the server under it (ip netns exec,
  # unshare, sh, the fastdds wrapper and its fast-discovery-server) outlived a kill of that pid
  # alone, still running after the suite.
  for pid in "${pids[@]}"; do kill -TERM -- "-$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    timeout 10 tail --pid="$pid" -f /dev/null 2>/dev/null || kill -KILL -- "-$pid" 2>/dev/null
  done
  for h in "${hosts[@]}" bridge; do ip netns del "$tag-$h" 2>/dev/null; done
  if ((failures > 0)); then
    for log in "$dir"/*.log; do echo "---- $log" >&2; tail -n 20 "$log" >&2; done
  fi
  rm -rf "$dir"
}
trap cleanup EXIT

# in HOST CMD...: runs CMD in that host's namespace, with a private /dev/shm (no shared
# memory can join two hosts).
in_host() {
  local host=$1; shift
  ip netns exec "$tag-$host" unshare --mount --propagation private -- sh -c \
    'mount -t tmpfs -o size=256m tmpfs /dev/shm && exec "$@"' in_host "$@"
}

ip netns add "$tag-bridge"
ip -n "$tag-bridge" link add br0 type bridge
ip -n "$tag-bridge" link set br0 up
address=1
for h in "${hosts[@]}"; do
  ip netns add "$tag-$h"
  ip -n "$tag-$h" link set lo up
  ip link add "v$tag$address" netns "$tag-$h" type veth peer name "p$address" netns "$tag-bridge"
  ip -n "$tag-bridge" link set "p$address" master br0 up
  ip -n "$tag-$h" addr add "10.78.0.$address/24" dev "v$tag$address"
  ip -n "$tag-$h" link set "v$tag$address" up
  # No multicast in or out, on any interface: discovery must go through the server.
  ip netns exec "$tag-$h" nft -f - <<'EOF'
table inet nomcast {
  chain out { type filter hook output priority 0; ip daddr 224.0.0.0/4 counter drop; }
  chain in { type filter hook input priority 0; ip daddr 224.0.0.0/4 counter drop; }
}
EOF
  address=$((address + 1))
done
server=10.78.0.1:11811
bus=(--transport udp --discovery-server "$server")

in_host ground fastdds discovery -i 0 -l 10.78.0.1 -p 11811 >"$dir/server.log" 2>&1 &
pids+=($!)
timeout 20 grep -q -m1 "Server is running" <(tail -n +1 -F "$dir/server.log" 2>/dev/null) ||
  fail "the discovery server did not start"

in_host uav1 "$bin/uavcov-uav" --id 1 "${bus[@]}" >"$dir/uav1.log" 2>&1 & pids+=($!)
in_host uav2 "$bin/uavcov-uav" --id 2 "${bus[@]}" >"$dir/uav2.log" 2>&1 & pids+=($!)
in_host ground "$bin/uavcov-monitor" --out "$dir/report" "${bus[@]}" >"$dir/monitor.log" 2>&1 &
monitor=$!; pids+=($monitor)
in_host ground "$bin/uavcov-world" "$fig9" --seed 3 --set duration=100 --barrier-timeout 20 "${bus[@]}" >"$dir/world.log" 2>&1 &
world=$!; pids+=($world)

timeout 120 tail --pid="$monitor" -f /dev/null || fail "the mission did not end within 120 s"
wait "$monitor" || fail "monitor exited with $?"
wait "$world" || fail "world exited with $?"

"$bin/uavcov" sim "$fig9" --seed 3 --set duration=100 --out "$dir/sim" -q --no-plots >/dev/null
cmp -s "$dir/sim/visits.csv" "$dir/report/visits.csv" || fail "visits differ from uavcov sim"
grep -q '"ticks_missed": 0' "$dir/report/report.json" || fail "the monitor missed ticks"
# The rules really dropped multicast (Fast DDS tried), so discovery came from the server.
dropped=$(ip netns exec "$tag-uav1" nft list table inet nomcast | grep -o 'packets [0-9]*' | awk '{s += $2} END {print s + 0}')
((dropped > 0)) || fail "no multicast was attempted and dropped: the test would not see a leak"
grep -q "joined" "$dir/world.log" || fail "the world saw no UAV"

((failures == 0)) && echo "ok: mission across 3 namespaces, multicast blocked ($dropped packets dropped), discovery through $server"
exit $((failures > 0))
