#!/usr/bin/env bash
# The container image and the compose swarm, with podman (Debian's podman 4.3 and runc). Every
# container runs inside this test's own network namespace (only lo up, unshare -n) on an internal
# network; only the image build reaches Debian's mirror, for apt. One case per CTest entry:
#   image      (fixture) the base image from the debian_root tarball, imported as debian:12; the
#              runtime image built by docker/Dockerfile from the package; its size; what
#              .dockerignore keeps out of the build context; that the image can draw the plots
#   driver     docker/swarm.py on small services: depends_on conditions, exit statuses, timeout,
#              nothing left behind
#   fig9       the compose swarm of `uavcov compose` flies figure 9 in real time; the monitor's
#              report against the one-host run; every node's healthcheck
#   fig9-loss  the same with each UAV's link losing 20 % of its packets each way
#   team4      a 4-UAV swarm, `uavcov compose --uavs 4`, flies team4
# podman's state (storage, networks, configuration) lives in BUILD_DIR/containers.
#   containers_test.sh CASE BUILD_DIR VERSION ROOT_TARBALL PROJECT_SOURCE_DIR
set -uo pipefail
[[ $# -eq 5 ]] || { echo "usage: $0 CASE BUILD_DIR VERSION ROOT_TARBALL PROJECT_SOURCE_DIR" >&2; exit 2; }
case=$1
build=$(readlink -f "$2")
version=$3
tarball=$(readlink -f "$4")
src=$(readlink -f "$5")
if ((EUID != 0)); then
  echo "SKIP: needs root (podman as root here, network, mount and PID namespaces)"
  exit 77
fi
for tool in podman runc nft nsenter; do
  command -v $tool >/dev/null || { echo "FAIL: $tool is missing (tools/setup.sh installs it)" >&2; exit 1; }
done
python3 -c 'import yaml' 2>/dev/null || { echo "FAIL: python3-yaml is missing (tools/setup.sh)" >&2; exit 1; }

failures=0
fail() { echo "FAIL [$case]: $*" >&2; failures=$((failures + 1)); }
result() { echo "RESULT case=$case $*"; }
uavcov=$build/bin/uavcov
swarm=$src/docker/swarm.py
image=uavcov-test  # not `uavcov`: a tag of the user's own stays untouched
seed=3
rate=20

# podman's configuration for this machine, beside its state: runc (crun refuses these hybrid
# cgroups), cgroupfs (no systemd), no default ulimits (not permitted here), files for events
# and logs (no journald).
state=$build/containers
mkdir -p "$state/networks"
cat >"$state/containers.conf" <<EOF
[containers]
default_ulimits = []
log_driver = "k8s-file"
[engine]
cgroup_manager = "cgroupfs"
runtime = "runc"
events_logger = "file"
[network]
network_config_dir = "$state/networks"
EOF
cat >"$state/storage.conf" <<EOF
[storage]
driver = "overlay"
graphroot = "$state/storage"
runroot = "$state/run"
EOF
export CONTAINERS_CONF=$state/containers.conf CONTAINERS_STORAGE_CONF=$state/storage.conf

work=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-containers-$case.XXXXXX")
cleanup() {
  if ((failures > 0)); then
    for log in "$work"/*.log "$work"/logs/*.log; do
      [[ -f $log ]] && { echo "---- $log" >&2; tail -n 25 "$log" >&2; }
    done
  fi
  rm -rf "$work"
}
trap cleanup EXIT

# isolated SECONDS CMD...: CMD in a network namespace of its own with only lo up, and its own
# mount and PID namespaces: every container and podman helper it starts dies with it.
isolated() {
  local seconds=$1; shift
  timeout -k 10 "$seconds" unshare --net --mount --propagation private --pid --fork --kill-child \
    --mount-proc -- sh -c 'ip link set lo up && exec "$@"' isolated "$@"
}

# A crashed earlier run may have left containers of this test behind (they cannot run: their
# namespaces died with it); only this test's storage is touched.
isolated 120 podman rm -a -f >/dev/null 2>&1

json() { python3 -c "import json, sys; r = json.load(open(sys.argv[1])); print($2)" "$1"; }

# same_mission ONE_HOST CONTAINERS: what must be equal between the one-host report and the
# swarm's: the mission (scenario, algorithm, seed, settings), the roster, the targets, every
# target visited; the swarm's covers the whole mission.
same_mission() {
  python3 - "$1/report.json" "$2/report.json" <<'EOF'
import json, sys
one, swarm = (json.load(open(p)) for p in sys.argv[1:])
problems = []
for key in ("scenario", "algorithm", "seed", "duration_s", "dt_s", "camera", "region"):
    if one.get(key) != swarm.get(key):
        problems.append(f"{key}: one host {one.get(key)!r}, containers {swarm.get(key)!r}")
ids = lambda r, k: [x.get("id") for x in r[k]]
if ids(one, "uavs") != ids(swarm, "uavs"):
    problems.append(f"roster: one host {ids(one, 'uavs')}, containers {ids(swarm, 'uavs')}")
if ids(one, "targets") != ids(swarm, "targets"):
    problems.append(f"targets: one host {ids(one, 'targets')}, containers {ids(swarm, 'targets')}")
for r, who in ((one, "one host"), (swarm, "containers")):
    unseen = [t.get("id") for t in r["targets"] if t["visits"] == 0]
    if unseen:
        problems.append(f"{who}: targets never visited: {unseen}")
if swarm["observed_to_s"] < swarm["duration_s"]:
    problems.append(f"the swarm's report stops at {swarm['observed_to_s']} s of {swarm['duration_s']}")
print(f"tau one host {one['max_revisit_s']:.1f} s, containers {swarm['max_revisit_s']:.1f} s; "
      f"ticks missed {swarm['ticks_missed']}")
for p in problems:
    print("MISMATCH " + p)
sys.exit(1 if problems else 0)
EOF
}

# same_as_one_host MISSION: the swarm's report of MISSION against the one-host run's.
same_as_one_host() {
  if [[ -f $work/runs/$1/report.json ]]; then
    same_mission "$work/one" "$work/runs/$1" >"$work/compare.log" 2>&1 ||
      fail "the swarm's report and the one-host run's differ: $(grep MISMATCH "$work/compare.log")"
    result "$(head -1 "$work/compare.log")"
  else
    fail "the monitor wrote no report (runs/$1/report.json)"
  fi
}

# fly NAME SCENARIO [compose options] -- [swarm.py options]: the scenario's compose swarm in real
# time, its report in $work/runs/<mission>, the one-host run of it in $work/one; the swarm's
# output in $work/NAME.log.
fly() {
  local name=$1 scenario=$2; shift 2
  local compose_args=() swarm_args=()
  while (($#)) && [[ $1 != -- ]]; do compose_args+=("$1"); shift; done
  (($#)) && shift
  swarm_args=("$@")
  "$uavcov" compose "$scenario" --seed $seed "${compose_args[@]}" -o "$work/compose.yaml" ||
    { fail "uavcov compose $scenario"; return 1; }
  "$uavcov" sim "$scenario" --seed $seed --out "$work/one" -q >/dev/null || fail "uavcov sim $scenario"
  local start=$(date +%s) rc
  IMAGE=$image RATE=$rate RUNS=$work/runs isolated 420 python3 "$swarm" -f "$work/compose.yaml" \
    --timeout 360 --logs "$work/logs" "${swarm_args[@]}" >"$work/$name.log" 2>&1
  rc=$?
  result "swarm=$name exit=$rc wall_s=$(($(date +%s) - start))"
  ((rc == 0)) || fail "the swarm exited with $rc (the monitor's status, or the swarm's own)"
}

# every_node_healthy SERVICE...: each became healthy during the mission (swarm.py says so).
every_node_healthy() {
  local s
  for s in "$@"; do
    grep -qE "\] $s healthy after" "$work/$name.log" || fail "$s never became healthy"
  done
}

deb=$build/uavcov_${version}_amd64.deb

case $case in
  image)
    [[ -f $deb ]] || { fail "no $deb (the package_deb test makes it)"; exit 1; }
    [[ -f $tarball ]] || { fail "no $tarball (the debian_root test makes it)"; exit 1; }
    # The base image: the tarball as debian:12, again only when the tarball is newer.
    if ! podman image exists debian:12 || [[ $tarball -nt $state/debian-imported ]]; then
      start=$(date +%s)
      podman import -q "$tarball" debian:12 >/dev/null || { fail "podman import $tarball"; exit 1; }
      touch "$state/debian-imported"
      result "import_s=$(($(date +%s) - start))"
    fi
    # The runtime image from the package, as `--build-arg PACKAGE=built` takes it from a build
    # folder. The build reaches Debian's mirror through the machine's network (--network host:
    # apt only, no DDS); apt's downloads come from the package test's cache when it has them.
    mkdir -p "$work/context/build" "$(dirname "$tarball")/apt-archives/partial"
    cp "$deb" "$work/context/build/"
    start=$(date +%s)
    timeout 1200 podman build --network host --pull=never --build-arg PACKAGE=built \
      --volume "$(dirname "$tarball")/apt-archives:/var/cache/apt/archives" \
      -f "$src/docker/Dockerfile" -t $image "$work/context" >"$work/build.log" 2>&1 ||
      { fail "podman build of docker/Dockerfile"; exit 1; }
    size=$(podman image inspect $image --format '{{.Size}}')
    result "build_s=$(($(date +%s) - start)) image_mb=$((size / 1000000))"
    # What .dockerignore keeps out of the context: only sources, and of build/ the package.
    printf 'FROM debian:12\nCOPY . /context\n' >"$work/context.Dockerfile"
    podman build --network none --pull=never -f "$work/context.Dockerfile" -t uavcov-context-test \
      "$src" >"$work/context-build.log" 2>&1 || fail "podman build of the repository's context"
    id=$(podman create uavcov-context-test true)
    podman export "$id" | tar -t | grep '^context/' >"$work/context.txt"
    podman rm -f "$id" >/dev/null; podman rmi -f uavcov-context-test >/dev/null
    grep -qx 'context/CMakeLists.txt' "$work/context.txt" || fail "the context lacks the sources"
    grep -qx 'context/docker/Dockerfile' "$work/context.txt" || fail "the context lacks docker/"
    leaked=$(grep -E '^context/(\.git|runs|docker/runs|figures)/|^context/build[^/]*/.' "$work/context.txt" |
             grep -vE '^context/build/uavcov_[^/]*\.deb$' | head -5)
    [[ -z $leaked ]] || fail ".dockerignore lets through: $leaked"
    result "context_files=$(wc -l <"$work/context.txt")"
    # The image can draw: a report's plots, with no network at all.
    mkdir -p "$work/runs"
    isolated 300 podman run --rm --network none -v "$work/runs:/runs" $image sh -c \
      "uavcov sim /usr/share/uavcov/scenarios/fig9.yaml --seed $seed --out /runs/sim -q && uavcov report /runs/sim" \
      >"$work/plot.log" 2>&1 || fail "uavcov sim + report in the image"
    [[ -s $work/runs/sim/snapshots.png ]] || fail "the image drew no snapshots.png"
    ;;

  driver)
    # a becomes healthy after a second; b waits for that, finds a by name, exits 3: the swarm's
    # status. Then a service that fails first, a timeout, and a bad file.
    cat >"$work/driver.yaml" <<EOF
name: uavcov-driver
services:
  a:
    image: $image
    networks: [net]
    command: ["sh", "-c", "sleep 1; touch /tmp/ready; exec sleep 60"]
    healthcheck: {test: ["CMD", "test", "-e", "/tmp/ready"], interval: 1s, retries: 5}
    stop_grace_period: 1s
  b:
    image: \${DRIVER_IMAGE}
    networks: [net]
    depends_on: {a: {condition: service_healthy}}
    command: ["sh", "-c", "getent hosts a && exit 3"]
networks:
  net: {internal: true}
EOF
    DRIVER_IMAGE=$image isolated 120 python3 "$swarm" -f "$work/driver.yaml" --exit-code-from b \
      --timeout 90 >"$work/driver.log" 2>&1
    rc=$?
    ((rc == 3)) || fail "swarm exited with $rc, not b's 3"
    healthy=$(grep -n '\] a healthy after' "$work/driver.log" | cut -d: -f1)
    started=$(grep -n '\] b started' "$work/driver.log" | cut -d: -f1)
    [[ -n $healthy && -n $started ]] && ((healthy < started)) || fail "b did not wait for a to be healthy"
    # a fails after it was healthy: while b, the exit service, goes on past the failure grace the
    # swarm stops, 1; when b ends within it (a UAV that failed leaving the bus after the mission),
    # the swarm's status is b's.
    failing() {  # failing B_COMMAND
      cat <<EOF
name: uavcov-driver
services:
  a:
    image: $image
    networks: [net]
    command: ["sh", "-c", "touch /tmp/ready; sleep 2; exit 4"]
    healthcheck: {test: ["CMD", "test", "-e", "/tmp/ready"], interval: 1s}
  b:
    image: $image
    networks: [net]
    depends_on: {a: {condition: service_healthy}}
    command: $1
    stop_grace_period: 1s
networks:
  net: {internal: true}
EOF
    }
    failing '["sleep", "60"]' >"$work/failing.yaml"
    isolated 120 python3 "$swarm" -f "$work/failing.yaml" --exit-code-from b --timeout 90 \
      --failure-grace 3 >"$work/failing.log" 2>&1
    rc=$?
    ((rc == 1)) && grep -q '\] a failed (exit 4)' "$work/failing.log" &&
      grep -q '\] b has not ended 3 s after a failed' "$work/failing.log" ||
      fail "b going on after a failed: exit $rc, not 1 after the failure grace"
    failing '["sh", "-c", "sleep 5; exit 0"]' >"$work/late.yaml"
    isolated 120 python3 "$swarm" -f "$work/late.yaml" --exit-code-from b --timeout 90 \
      --failure-grace 20 >"$work/late.log" 2>&1
    rc=$?
    ((rc == 0)) && grep -q '\] a failed (exit 4)' "$work/late.log" ||
      fail "b ending 0 within the failure grace after a failed: exit $rc, not b's 0"
    printf 'services:\n  a: {image: %s, command: [sleep, "60"], stop_grace_period: 1s}\n' $image \
      >"$work/timeout.yaml"
    isolated 120 python3 "$swarm" -f "$work/timeout.yaml" --exit-code-from a --timeout 4 \
      >"$work/timeout.log" 2>&1
    rc=$?
    ((rc == 124)) || fail "--timeout 4 before a ends: exit $rc, not 124"
    printf 'services:\n  a: {image: x, ports: ["80:80"]}\n' >"$work/bad.yaml"
    python3 "$swarm" -f "$work/bad.yaml" >"$work/bad.log" 2>&1
    rc=$?
    ((rc == 1)) && grep -q 'services.a: not supported here: ports' "$work/bad.log" ||
      fail "a compose file with ports: exit $rc, $(cat "$work/bad.log")"
    left=$(isolated 60 podman ps -a --format '{{.Names}}')
    [[ -z $left ]] || fail "containers left behind: $left"
    left=$(isolated 60 podman network ls --format '{{.Name}}' | grep -v '^podman$')
    [[ -z $left ]] || fail "networks left behind: $left"
    ;;

  fig9 | fig9-loss)
    name=$case
    if [[ $case == fig9-loss ]]; then
      fly "$name" "$src/scenarios/fig9.yaml" -- --loss uav1=20 --loss uav2=20
      for u in uav1 uav2; do
        drops=$(sed -nE "s/.*\] $u: loss dropped ([0-9]+) packets in, ([0-9]+) out/\1 \2/p" "$work/$name.log")
        read -r din dout <<<"${drops:-0 0}"
        ((din > 0 && dout > 0)) || fail "$u's link dropped nothing ($din in, $dout out)"
        result "$u dropped_in=$din dropped_out=$dout"
      done
    else
      fly "$name" "$src/scenarios/fig9.yaml"
      every_node_healthy discovery monitor uav1 uav2 world
    fi
    same_as_one_host fig9
    ;;

  team4)
    name=$case
    fly "$name" "$src/scenarios/team4.yaml" --uavs 4
    [[ $(grep -c '^  uav[0-9]*:$' "$work/compose.yaml") == 4 ]] || fail "the compose file has not 4 UAV services"
    every_node_healthy discovery monitor uav1 uav2 uav3 uav4 world
    same_as_one_host team4
    ;;

  *) echo "unknown case $case" >&2; exit 2 ;;
esac
((failures == 0)) && echo "containers [$case]: passed"
exit $((failures > 0))
