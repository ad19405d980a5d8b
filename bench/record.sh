#!/usr/bin/env bash
# What recording costs a lockstep run (bench/record.py), in its own network namespace.
#   bench/record.sh [--build DIR] [--repeats 5] [--scenario FILE]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exec "$here/../tools/isolated" python3 "$here/record.py" "$@"
