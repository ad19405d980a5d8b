# World, monitor and N UAVs as containers on one bridge network, UDP between them (shared
# memory cannot cross containers), discovery through a Fast DDS discovery server (no multicast
# needed: works on networks and orchestrators that drop it).
#   docker compose -f docker/compose.yaml up --build      (docker/README.md)
# UAV ids: one service per id (uav1, uav2, ...), because the id must match the scenario's roster
# and a replica index is not stable across restarts. Add a service per extra UAV.
x-uavcov: &uavcov
  image: uavcov
  build: {context: .., dockerfile: docker/Dockerfile}
  networks: [swarm]

services:
  discovery:
    <<: *uavcov
    command: ["fastdds", "discovery", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
  world:
    <<: *uavcov
    depends_on: [discovery]
    command: ["sh", "-c", "exec uavcov-world scenarios/${SCENARIO:-fig9.yaml} --mode ${MODE:-realtime} --rate ${RATE:-5} --transport udp --discovery-server discovery:11811"]
  monitor:
    <<: *uavcov
    depends_on: [discovery]
    volumes: ["../runs:/opt/uavcov/runs"]
    command: ["uavcov-monitor", "--out", "runs/compose", "--transport", "udp", "--discovery-server", "discovery:11811"]
  uav1:
    <<: *uavcov
    depends_on: [discovery]
    command: ["uavcov-uav", "--id", "1", "--transport", "udp", "--discovery-server", "discovery:11811"]
  uav2:
    <<: *uavcov
    depends_on: [discovery]
    command: ["uavcov-uav", "--id", "2", "--transport", "udp", "--discovery-server", "discovery:11811"]

networks:
  swarm: {}
