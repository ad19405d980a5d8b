# Hosts as network namespaces, for the net tests (sourced by net_test.sh; needs root).
#
# net_up HOST...: one namespace per HOST (e.g. world uav1 uav2), each with lo up and one veth
# (eth0, 10.77.0.<index+1>/24) into a bridge that lives in a namespace of its own, so nothing
# touches the machine's real interfaces. Names carry a per-run prefix so parallel tests never
# collide. Multicast (DDS discovery) is routed over eth0; the bridge does not snoop IGMP, so
# multicast reaches every port.
#
# on HOST CMD...: execs CMD in HOST's namespace with a private /dev/shm (UDP-only transport
# should never touch it; the private mount makes sure a stray segment cannot link two hosts).
# net_down: removes every namespace made (the caller's EXIT trap calls it).

net_prefix="un$$"          # interface and namespace names: short, unique per test process
net_hosts=()
declare -A net_addr net_index

net_ns() { echo "$net_prefix-$1"; }

net_up() {
  ip netns add "$net_prefix-br" || return 1
  ip -n "$net_prefix-br" link set lo up
  ip -n "$net_prefix-br" link add br0 type bridge mcast_snooping 0 || return 1
  ip -n "$net_prefix-br" link set br0 up
  local i=0 host
  for host in "$@"; do
    i=$((i + 1))
    local ns=$net_prefix-$host
    ip netns add "$ns" || return 1
    net_hosts+=("$host")
    net_addr[$host]=10.77.0.$i
    net_index[$host]=$i
    ip -n "$ns" link set lo up
    # Created inside the bridge namespace with its peer moved straight into the host.
    ip -n "$net_prefix-br" link add "p$i" type veth peer name eth0 netns "$ns" || return 1
    ip -n "$net_prefix-br" link set "p$i" master br0 up
    ip -n "$ns" addr add "10.77.0.$i/24" dev eth0
    ip -n "$ns" link set eth0 multicast on up
    ip -n "$ns" route add 224.0.0.0/4 dev eth0
  done
}

net_down() {
  local host
  for host in "${net_hosts[@]}"; do ip netns del "$net_prefix-$host" 2>/dev/null; done
  ip netns del "$net_prefix-br" 2>/dev/null
  net_hosts=()
}

# It execs (no fork along the way), so `on HOST CMD &` leaves $! the pid of CMD itself: signals
# sent to it reach the process under test.
on() {
  local host=$1; shift
  exec ip netns exec "$net_prefix-$host" unshare --mount --propagation private -- sh -c \
    'mount -t tmpfs -o size=64m,mode=1777 tmpfs /dev/shm && exec "$@"' on-host "$@"
}

# loss HOST FROM PERCENT: HOST drops PERCENT % of the packets it receives from host FROM, at
# random (multicast sends one packet to every host, so loss is made on the receiving side).
loss() {
  local ns=$net_prefix-$1
  ip netns exec "$ns" nft add table inet uavcov_loss || return 1
  ip netns exec "$ns" nft add chain inet uavcov_loss input \
    '{ type filter hook input priority 0; policy accept; }' || return 1
  if (($3 >= 100)); then  # numgen's range stops at 99: a full cut is a plain drop
    ip netns exec "$ns" nft add rule inet uavcov_loss input ip saddr "${net_addr[$2]}" counter drop
  else
    ip netns exec "$ns" nft add rule inet uavcov_loss input ip saddr "${net_addr[$2]}" \
      numgen random mod 100 \< "$3" counter drop
  fi
}

# dropped HOST: packets HOST's loss rules dropped so far.
dropped() {
  ip netns exec "$net_prefix-$1" nft list table inet uavcov_loss 2>/dev/null |
    awk '/counter packets/ { for (i = 1; i < NF; i++) if ($i == "packets") n += $(i + 1) } END { print n + 0 }'
}

# link_down HOST / link_up HOST: a partition of HOST from everybody, and its healing.
link_down() { ip -n "$net_prefix-$1" link set eth0 down; }
link_up() {
  ip -n "$net_prefix-$1" link set eth0 up &&
    ip -n "$net_prefix-$1" route replace 224.0.0.0/4 dev eth0
}
