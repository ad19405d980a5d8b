# uavcov on Debian 12: a build stage with the -dev packages, and a runtime stage with only the
# shared libraries and the executables (world, UAV, monitor, uavcov, fastdds discovery server).
#   docker build -f docker/Dockerfile -t uavcov .
FROM debian:12 AS build
RUN apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev libboost-program-options-dev \
      nlohmann-json3-dev libfastrtps-dev libfastcdr-dev fastddsgen libgdal-dev \
    && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DUAVCOV_BUILD_TESTS=OFF \
      -DUAVCOV_BUILD_BENCHMARKS=OFF \
    && cmake --build /build -j"$(nproc)" --target uavcov uavcov-world uavcov-uav uavcov-monitor

FROM debian:12
RUN apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libtinyxml2-9 libyaml-cpp0.7 libboost-program-options1.74.0 \
      libgdal32 fastdds-tools \
      openssl python3 \
    && rm -rf /var/lib/apt/lists/*
COPY --from=build /build/bin/ /opt/uavcov/bin/
COPY scenarios/ /opt/uavcov/scenarios/
ENV PATH=/opt/uavcov/bin:$PATH
WORKDIR /opt/uavcov
# Containers never share memory: every process talks UDP (see docker/README.md).
ENTRYPOINT []
CMD ["uavcov", "--help"]
