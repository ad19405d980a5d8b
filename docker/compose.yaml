# The uavcov swarm of mission fig9 (UAVs 1, 2), one container per process,
# written by `uavcov compose scenarios/fig9.yaml`. Start it with (docker/README.md)
#   docker compose -f FILE up --exit-code-from monitor
#   docker/swarm.py -f FILE                                  (podman)
# The containers are on an internal network (no route off it) and talk UDP, discovery
# through the Fast DDS discovery server. The swarm ends with the monitor. Variables:
# IMAGE (default uavcov), MODE (realtime or lockstep), RATE (simulated seconds per
# second in real time, default 5), RUNS (the host's report folder, default ./runs).
name: uavcov-fig9

x-node: &node
  image: ${IMAGE:-uavcov}
  networks: [swarm]
  depends_on:
    discovery: {condition: service_healthy}
  # Healthy once the process has joined the mission: its status file says briefed, flying or
  # holding (waiting before the mission, finishing, finished or failed after it).
  healthcheck:
    test: ["CMD", "grep", "-qxE", "briefed|flying|holding", "/tmp/uavcov.status"]
    interval: 1s
    timeout: 1s
    retries: 3
    start_period: 120s

services:
  discovery:
    image: ${IMAGE:-uavcov}
    networks: [swarm]
    command: ["fastdds", "discovery", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
    # It ends on SIGINT (Ctrl-C); SIGTERM it ignores, as a container's first process.
    stop_signal: SIGINT
    # Healthy once it listens on UDP 11811 (hexadecimal 2E23 in /proc/net/udp).
    healthcheck:
      test: ["CMD", "grep", "-q", ":2E23 ", "/proc/net/udp"]
      interval: 1s
      timeout: 1s
      retries: 30

  monitor:
    <<: *node
    volumes: ["${RUNS:-./runs}:/runs"]
    command: ["uavcov-monitor", "--out", "/runs/fig9", "--status-file", "/tmp/uavcov.status", "--transport", "udp", "--discovery-server", "discovery:11811"]

  uav1:
    <<: *node
    command: ["uavcov-uav", "--id", "1", "--status-file", "/tmp/uavcov.status", "--transport", "udp", "--discovery-server", "discovery:11811"]

  uav2:
    <<: *node
    command: ["uavcov-uav", "--id", "2", "--status-file", "/tmp/uavcov.status", "--transport", "udp", "--discovery-server", "discovery:11811"]

  # Last: in real time it flies as soon as the roster's UAVs are there.
  world:
    <<: *node
    depends_on:
      discovery: {condition: service_healthy}
      monitor: {condition: service_started}
      uav1: {condition: service_started}
      uav2: {condition: service_started}
    command: ["uavcov-world", "/usr/share/uavcov/scenarios/fig9.yaml", "--mode", "${MODE:-realtime}", "--rate", "${RATE:-5}", "--status-file", "/tmp/uavcov.status", "--transport", "udp", "--discovery-server", "discovery:11811"]

networks:
  swarm:
    internal: true
