# uavcov's runtime image: Debian 12 with the uavcov Debian package installed by apt, so that it
# holds what `apt install ./uavcov_*.deb` puts on a machine (the executables, fastdds for the
# discovery server, the scenarios, python3-matplotlib for the plots) and nothing of a build.
# The package comes from a build stage (the default) or from the build folder:
#   docker build -f docker/Dockerfile -t uavcov .                         build it from source
#   cmake --build build --target package &&
#     docker build -f docker/Dockerfile --build-arg PACKAGE=built -t uavcov .   build/uavcov_*.deb
# (podman: the same with `podman build`, but podman 4.3 needs --build-arg PACKAGE=source given:
# its skipping of unused stages ignores an ARG's default; docker/README.md)
ARG PACKAGE=source

# The package built from the sources in the context (.dockerignore keeps build/ and .git out).
FROM debian:12 AS package-source
RUN apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config file help2man libeigen3-dev libyaml-cpp-dev \
      libboost-program-options-dev nlohmann-json3-dev libfastrtps-dev libfastcdr-dev fastddsgen \
      libgdal-dev \
    && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DUAVCOV_BUILD_TESTS=OFF \
      -DUAVCOV_BUILD_BENCHMARKS=OFF \
    && cmake --build /build -j"$(nproc)" \
    && cd /build && cpack -G DEB && mkdir /package && mv /build/uavcov_*.deb /package/

# The package the host built (`cmake --build build --target package`).
FROM debian:12 AS package-built
COPY build/uavcov_*.deb /package/

FROM package-${PACKAGE} AS package

# Unsafe I/O: dpkg skips its fsyncs, which buy nothing in a layer written once (minutes saved).
FROM debian:12
COPY --from=package /package/ /tmp/package/
RUN apt-get update \
    && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
         -o Dpkg::Options::=--force-unsafe-io /tmp/package/uavcov_*.deb \
    && rm -rf /var/lib/apt/lists/* /tmp/package
# The monitor's report folder (compose mounts the host's runs/ here).
WORKDIR /runs
# Containers share no memory: every process talks UDP (docker/README.md).
CMD ["uavcov", "--help"]
