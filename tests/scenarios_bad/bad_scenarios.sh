#!/usr/bin/env bash
# Every malformed scenario in this folder is refused by `uavcov check` with a non-zero exit and
# exactly one error line, which starts with the file's .expect text ("file:line: key: expected").
#   bad_scenarios.sh UAVCOV_BINARY
# Each check runs under an address-space and CPU-time limit (prlimit) as well as `timeout`: a
# regression that allocates wildly (once, /dev/zero grew to 24 GB) or spins fails here with a
# wrong message instead of eating the machine. The limits leave a real scenario room to load,
# which the first check below asserts.
set -uo pipefail
uavcov=$(readlink -f "$1")
src=$(cd "$(dirname "$0")/../.." && pwd)
cd "$(dirname "$0")"
failures=0 n=0
memory_limit=$((512 * 1024 * 1024))  # bytes of address space: fig9 checks in 256 MB, not in 128 (libraries)
cpu_limit=10                          # s
bounded() { timeout 20 prlimit --as=$memory_limit --cpu=$cpu_limit "$@"; }
for good in "$src/scenarios/fig9.yaml" "$src/scenarios/team4.yaml"; do
  out=$(bounded "$uavcov" check "$good" 2>&1) ||
    { echo "FAIL the limits refuse a good scenario, $good: $out"; failures=$((failures + 1)); }
done
for f in *.yaml; do
  n=$((n + 1))
  expect=$(<"${f%.yaml}.expect")
  out=$(bounded "$uavcov" check "$f" 2>&1); rc=$?
  if ((rc == 0 || rc >= 124)); then
    echo "FAIL $f: exit $rc"; failures=$((failures + 1)); continue
  fi
  first=$(grep -m1 -F "$f:" <<<"$out")
  if [[ $first != "$expect"* ]]; then
    echo "FAIL $f: expected '$expect...', got: $out"; failures=$((failures + 1))
  elif (($(grep -c -F "$f:" <<<"$out") != 1)); then
    echo "FAIL $f: more than one error: $out"; failures=$((failures + 1))
  fi
done
# What is not a scenario file at all: a character device that never ends and a FIFO nobody writes
# to are refused at once, naming the file and what it is, without reading them (under the limits:
# reading /dev/zero would run out of address space, and a wrong message fails).
fifo=$(mktemp -u "${TMPDIR:-/tmp}/uavcov-bad-fifo.XXXXXX")
mkfifo "$fifo"
trap 'rm -f "$fifo"' EXIT
for f in /dev/zero "$fifo"; do
  n=$((n + 1))
  out=$(bounded "$uavcov" check "$f" 2>&1); rc=$?
  if ((rc == 0 || rc >= 124)) || ! grep -q -F "$f" <<<"$out" ||
     ! grep -q -E "a character device|a FIFO" <<<"$out"; then
    echo "FAIL $f: exit $rc: $out"; failures=$((failures + 1))
  fi
done
echo "$((n - failures)) of $n malformed scenarios refused with the expected error"
exit $((failures > 0))
