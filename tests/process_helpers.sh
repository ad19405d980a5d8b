# Shared by the end-to-end test scripts that start real processes (tests/distributed,
# tests/security, tests/interop, tests/record). Before sourcing: `case` (the case name) and `dir` (a scratch folder, removed
# at exit). Gives background jobs with logs in $dir, bounded waits on their log lines or exits,
# and a cleanup that stops them all and shows their logs when something failed.
set -m  # background jobs get their own process group and keep SIGINT (bash ignores it otherwise)
pids=()
failures=0

cleanup() {
  for pid in "${pids[@]}"; do kill -TERM -- "-$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do timeout 10 tail --pid="$pid" -f /dev/null 2>/dev/null || kill -KILL -- "-$pid" 2>/dev/null; done
  if ((failures > 0)); then
    for log in "$dir"/*.log; do [[ -f $log ]] && { echo "---- $log" >&2; tail -n 30 "$log" >&2; }; done
  fi
  rm -rf "$dir"
}
trap cleanup EXIT

fail() { echo "FAIL [$case]: $*" >&2; failures=$((failures + 1)); }

# json FILE EXPR: evaluates a Python expression over a JSON file (a report: `r`).
json() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print($2)" "$1"; }

# start NAME CMD...: runs CMD in the background with its output in $dir/NAME.log.
start() {
  local name=$1; shift
  "$@" >"$dir/$name.log" 2>&1 &
  pids+=($!)
  eval "pid_$name=$!"
}

# wait_line NAME PATTERN SECONDS: true once NAME's log has a line matching PATTERN.
wait_line() {
  timeout "$3" grep -q -m1 -E "$2" <(tail -n +1 -F "$dir/$1.log" 2>/dev/null)
}

# wait_exit PID SECONDS: the exit status of a background job, 124 if it outlived SECONDS.
wait_exit() {
  if ! timeout "$2" tail --pid="$1" -f /dev/null; then return 124; fi
  wait "$1"
}

# same_files A B FILE...: each FILE is byte-identical in folders A and B.
same_files() {
  local a=$1 b=$2; shift 2
  for f in "$@"; do
    cmp -s "$a/$f" "$b/$f" || fail "$f differs between $a and $b: $(diff "$a/$f" "$b/$f" | head -3)"
  done
}
