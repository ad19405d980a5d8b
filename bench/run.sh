#!/usr/bin/env bash
# Whole-run benchmark (bench/bench.py) in its own network namespace, as every DDS process here.
#   bench/run.sh [--build DIR] [--repeats 3] [--teams 2,8,32] [--json FILE]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exec "$here/../tools/isolated" python3 "$here/bench.py" "$@"
