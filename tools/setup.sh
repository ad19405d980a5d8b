#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages), configures and builds uavcov into ./build.
#   tools/setup.sh          build (Release)
#   tools/setup.sh --test   build, then run the whole test suite (CTest)
# Run as root on a fresh machine (apt-get needs it); later runs only build.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${UAVCOV_BUILD:-$here/build}
jobs=${UAVCOV_JOBS:-$(nproc)}

packages=(
  build-essential cmake pkg-config clang
  libeigen3-dev libyaml-cpp-dev libboost-program-options-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libgdal-dev
  help2man file mmdebstrap podman runc containernetworking-plugins python3-yaml
  cyclonedds-dev cyclonedds-tools
  iproute2 nftables openssl libssl-dev tshark
  python3 python3-matplotlib python3-numpy python3-jsonschema chromium
)
# The record tests read recordings with the field's readers from npm (tests/record); a Node.js
# of another origin that brings its own npm is fine.
command -v npm >/dev/null || packages+=(nodejs npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DUAVCOV_WERROR=ON >/dev/null
cmake --build "$build" -j "$jobs"

if [[ "${1:-}" == "--test" ]]; then
  # Tests that start DDS participants make their own network namespaces (they need root).
  ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 1200
fi
