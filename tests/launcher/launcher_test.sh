#!/usr/bin/env bash
# `uavcov run` against fake children (fakes/: shell scripts named uavcov-world, uavcov-uav and
# uavcov-monitor, selected with UAVCOV_BIN_DIR, plus a fake `fastdds` first on PATH). The fakes
# record their arguments, and marker files when they start and when they get SIGTERM; they never
# start DDS, so this test needs no network namespace.
#   launcher_test.sh PATH/TO/uavcov PROJECT_SOURCE_DIR
# Synchronisation is by a FIFO, never by sleeping: a fake that must be stopped writes one line to
# it once its SIGTERM trap is installed. Every launcher run is bounded by `timeout`.
set -uo pipefail
[[ $# -eq 2 ]] || { echo "usage: $0 UAVCOV_BINARY PROJECT_SOURCE_DIR" >&2; exit 2; }
uavcov=$(readlink -f "$1")
src=$(readlink -f "$2")
fakes=$(cd "$(dirname "$0")" && pwd)/fakes
fig9=$src/scenarios/fig9.yaml
root=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-launcher-test.XXXXXX")
trap 'rm -rf "$root"' EXIT
failures=0
case_failures=0

fail() {
  echo "FAIL [$case]: $*" >&2
  failures=$((failures + 1))
  case_failures=$((case_failures + 1))
}

# Shows what the launcher printed when the case that just ended failed.
end_case() {
  if ((case_failures > 0)); then
    echo "---- $case: stdout" >&2
    cat "$dir/stdout" >&2 2>/dev/null
    echo "---- $case: stderr" >&2
    cat -v "$dir/stderr" >&2 2>/dev/null
    echo "----" >&2
  else
    echo "ok   [$case]"
  fi
}

# new_case NAME FAKE_CASE: a fresh folder (the working directory), with the fakes' FIFO held open
# for reading and writing on fd 3, so that a fake writing to it never blocks.
new_case() {
  [[ -n ${case:-} ]] && end_case
  case=$1
  case_failures=0
  dir=$root/$1
  mkdir -p "$dir"
  cd "$dir" || exit 1
  exec 3<&-
  mkfifo "$dir/ready"
  exec 3<>"$dir/ready"
  export FAKE_DIR=$dir FAKE_CASE=$2
  bin_dir=$fakes
}

# launch ARGS...: `uavcov run --no-plots ARGS` in the foreground; sets rc. (The fake monitor
# writes only report.json, which is all the summary needs; the plots need the whole folder.)
launch() {
  UAVCOV_BIN_DIR=$bin_dir PATH="$fakes/path:$PATH" timeout 60 "$uavcov" run --no-plots "$@" \
    >"$dir/stdout" 2>"$dir/stderr" 3>&-
  rc=$?
}

# launch_background ARGS...: `uavcov run --no-plots ARGS` as a background job ($job).
launch_background() {
  UAVCOV_BIN_DIR=$bin_dir PATH="$fakes/path:$PATH" timeout 60 "$uavcov" run --no-plots "$@" \
    >"$dir/stdout" 2>"$dir/stderr" 3>&- &
  job=$!
}

# wait_fifo N WORD: reads N lines "NAME WORD" from the fakes' FIFO (WORD "ready" stands for any
# PPID, which becomes $launcher_pid). False if they do not all come within 30 s.
wait_fifo() {
  local n=$1 word=$2 who what
  for ((i = 0; i < n; ++i)); do
    if ! read -r -t 30 -u 3 who what; then
      fail "only $i of $n fakes said '$word'"
      return 1
    fi
    if [[ $word == ready ]]; then
      [[ -z ${launcher_pid:-} || $launcher_pid == "$what" ]] || fail "$who has parent $what"
      launcher_pid=$what
    elif [[ $what != "$word" ]]; then
      fail "$who said '$what', expected '$word'"
    fi
  done
}

# Waits for the background job; sets rc. If the fakes never got ready, the job is stopped first.
wait_job() {
  [[ ${1:-} == stop ]] && kill "$job" 2>/dev/null
  wait "$job"
  rc=$?
}

expect_rc() { [[ $rc == "$1" ]] || fail "exit code $rc, expected $1"; }
expect_out() { grep -qF -- "$1" "$dir/stdout" || fail "stdout lacks '$1'"; }
expect_err() { grep -qF -- "$1" "$dir/stderr" || fail "stderr lacks '$1'"; }
expect_no_err() { ! grep -qF -- "$1" "$dir/stderr" || fail "stderr has '$1'"; }
expect_err_line() { grep -qxF -- "$1" "$dir/stderr" || fail "stderr lacks the line '$1'"; }
expect_no_err_line() { ! grep -qxF -- "$1" "$dir/stderr" || fail "stderr has the line '$1'"; }
expect_file() { for f; do [[ -e $dir/$f ]] || fail "no $f"; done; }
expect_no_file() { for f; do [[ ! -e $dir/$f ]] || fail "unexpected $f"; done; }
expect_nothing_started() {
  local started
  started=$(cd "$dir" && ls started.* args.fastdds 2>/dev/null | tr '\n' ' ')
  [[ -z $started ]] || fail "something ran: $started"
}
# expect_args NAME ARG...: the fake NAME got exactly these arguments.
expect_args() {
  local name=$1
  shift
  local got expected
  got=$(cat "$dir/args.$name" 2>/dev/null) || { fail "$name never started"; return; }
  expected=$(printf '%s\n' "$@")
  [[ $got == "$expected" ]] || fail "$name got [$(echo $got)], expected [$*]"
}

expect_summary() {
  expect_out "(voronoi, seed 3, distributed, 0-500 s)"
  expect_out "  target  visits  first(s)  mean gap(s)  max gap(s)"
  expect_out "       1       7       1.5         20.5        42.5"
  expect_out "       2       0     never          0.0         0.0"
  expect_out "  max revisit time tau = 42.5 s, smallest separation 3.25 m (closer than d_safe at 12 ticks)"
}

# (a) Happy path, default mission: everything exits 0, the summary comes from the report.
new_case happy happy
launch
expect_rc 0
expect_summary
expect_out "  report: runs/fig9-seed1/report.md"
expect_file runs/fig9-seed1/report.json
expect_args fastdds shm clean
expect_args world --domain 73
expect_args uav-1 --id 1 --id-check 0 --domain 73
expect_args uav-2 --id 2 --id-check 0 --domain 73
expect_args monitor --out runs/fig9-seed1 --no-summary --domain 73  # uavcov run prints the summary
expect_err "[world] world: flying"  # the world's stdout
expect_err "[world] world: mission complete"
expect_err "[uav 1] uav-1: flying"
expect_err "[uav 2] uav-2: flying"
expect_err "[monitor] monitor: report written to runs/fig9-seed1"
# Not a terminal: the '\r' progress line is rate-limited; the final one is an ordinary line.
expect_err_line "[monitor] progress 1"
expect_no_err "progress 2"
expect_no_err "progress 3"
expect_err_line "[monitor] progress 5"
[[ -s $dir/stdout ]] && ! grep -q '^\[' "$dir/stdout" || fail "children's lines on stdout"

# (e) Arguments: ids of the team, --out to the monitor, bus and log options to all, scenario
# options to the world only.
new_case arguments happy
bus=(--domain 7 --transport udp --dds-profile "$dir/profile.xml"
     --discovery-server 127.0.0.1:11811 --security "$dir/certs" --ros2-names)
logs=(--verbose --dds-log warning)
launch "$fig9" --seed 3 --set uav.vmax=0.8 --set duration=50 --mode realtime --rate 2.5 \
  --out "$dir/report" "${bus[@]}" "${logs[@]}"
expect_rc 0
expect_args world "$fig9" --seed 3 --set uav.vmax=0.8 --set duration=50 --mode realtime \
  --rate 2.5 "${bus[@]}" "${logs[@]}"
expect_args uav-1 --id 1 --id-check 0 "${bus[@]}" "${logs[@]}"
expect_args uav-2 --id 2 --id-check 0 "${bus[@]}" "${logs[@]}"
expect_args monitor --out "$dir/report" --no-summary "${bus[@]}" "${logs[@]}"
[[ $(cd "$dir" && ls started.uav-* | wc -l) == 2 ]] || fail "not exactly 2 UAVs started"
expect_out "  report: $dir/report/report.md"

# (e) One uavcov-uav per id of the team, whatever the ids.
new_case team happy
sed 's/^  - {id: 2, position: \[80, 80\].*/&\n  - {id: 7, position: [50, 10], heading_deg: 90}/' \
  "$fig9" > three.yaml
launch three.yaml --out out
expect_rc 0
expect_args uav-7 --id 7 --id-check 0 --domain 73
expect_file started.uav-1 started.uav-2
[[ $(ls started.uav-* | wc -l) == 3 ]] || fail "not exactly 3 UAVs started"
expect_args world three.yaml --domain 73

# (b) --strict: a UAV fails and the launcher names it, shows the end of its stderr (even when
# quiet), stops the others with SIGTERM and exits 1.
new_case uav_fails uav_fails
launch "$fig9" --out out --quiet --strict
expect_rc 1
expect_err_line "uavcov run: uav 2 failed (exit 1):"
expect_err_line "  uav 2: lost the link, giving up"
expect_err_line "  uav 2: line 25"
expect_err_line "  uav 2: line 7"
expect_no_err_line "  uav 2: line 6"  # only the last 20 lines
expect_no_err "[uav 1]"                 # quiet: children's output is not streamed
expect_file term.monitor term.uav-1 term.world
expect_no_file term.uav-2

# (b1) Without --strict, a UAV that dies in flight leaves the team: the others fly the mission
# to its end, the summary is printed, and the run exits 3 naming the lost UAV.
new_case uav_dies uav_dies
launch "$fig9" --out out
expect_rc 3
expect_err "uavcov run: uav 2 died during the mission"
expect_err "uavcov run: the team flies on without it"
expect_err "uavcov run: the mission flew to its end without uav 2, lost during it (exit status 3)"
expect_out "max revisit time tau"
expect_no_file term.uav-1 term.world term.monitor

# (b1m) Without --strict, a monitor that dies in flight is started again with the same arguments
# (so that it merges the checkpoint in --out), on participant ids past the team's (fig9's UAVs
# take 2 and 3: not the killed one's ports); the report it writes says so and which ticks it
# lacks, and a restart that lost ticks exits 5.
new_case monitor_dies monitor_dies
launch "$fig9" --out out
expect_rc 5
expect_err "uavcov run: the monitor died during the mission (killed by signal 9"
expect_err "[monitor] monitor: recording"
expect_err "uavcov run: starting the monitor again (1 of at most 3)"
expect_err "uavcov run: the monitor was restarted 1 time(s) during the mission and its report lacks 20 ticks"
expect_out "the monitor missed 20 ticks of the world's clock (t = 30.0-32.0 s)"
expect_out "the monitor was restarted 1 time(s)"
expect_out "max revisit time tau"
[[ $(cat "$dir/restarts.monitor" 2>/dev/null) == "--out out --no-summary --domain 73 --participant-id 4" ]] ||
  fail "the monitor was not started again once with its arguments: $(cat "$dir/restarts.monitor" 2>/dev/null)"
expect_no_file term.world

# ... a restart whose merged report lacks no tick is a success,
new_case monitor_dies_clean monitor_dies_clean
launch "$fig9" --out out
expect_rc 0
expect_err "uavcov run: the monitor was restarted 1 time(s) during the mission; its report lacks no tick"
expect_no_err "ticks of the world's clock"

# ... a monitor that keeps dying is given up after 3 restarts (exit 1, the others stopped),
new_case monitor_keeps_dying monitor_keeps_dying
launch "$fig9" --out out
expect_rc 1
expect_err "uavcov run: starting the monitor again (3 of at most 3)"
expect_no_err "(4 of at most 3)"
expect_err_line "uavcov run: monitor failed (exit 1):"
[[ $(wc -l < "$dir/restarts.monitor") == 3 ]] || fail "not exactly 3 restarts"
expect_file term.world

# ... a monitor that refuses its arguments (exit 2) is not started again,
new_case monitor_refused monitor_refused
launch "$fig9" --out out
expect_rc 1
expect_err_line "uavcov run: monitor failed (exit 2):"
expect_no_err "starting the monitor again"
expect_no_file restarts.monitor

# ... and --strict stops the run at the first death.
new_case monitor_dies_strict monitor_dies
launch "$fig9" --out out --strict
expect_rc 1
expect_err "uavcov run: monitor failed (killed by signal 9"
expect_no_file restarts.monitor

# (b1') A report that says the mission was cut short is a failure (exit 1), summary printed.
new_case cut_short cut_short
launch "$fig9" --out out
expect_rc 1
expect_err "uavcov run: the mission was cut short before its last tick"
expect_out "the mission was cut short before its last tick (world_stopped)"

# (b1a) A UAV whose process ran to the end but that the team ended without (it never joined, or
# was taken for lost and did not come back) is lost to the result: exit 3, naming it; one that
# left and came back is not.
new_case uav_absent uav_absent
launch "$fig9" --out out
expect_rc 3
expect_err "uavcov run: the mission ended without UAV 2 (left at 0.0 s), out of the team"
expect_no_err "UAV 1 (left"
expect_out "max revisit time tau"

# (b2) A UAV that flew the mission and then failed while leaving the bus (exit status 4) is a
# warning: the mission and its report stand.
new_case after_last_clock after_last_clock
launch "$fig9" --out out
expect_rc 0
expect_err "uavcov run: warning: uav 2 ended badly after the mission (exit 4)"
expect_file out/report.json

# (c) SIGINT or SIGTERM to the launcher: SIGTERM to every child, the report the monitor wrote on
# its way out is summarised, exit 128 + signal.
for sig in INT TERM; do
  new_case "signal_$sig" interrupt
  launcher_pid=""
  launch_background --out out
  if wait_fifo 4 ready; then
    kill -s "$sig" "$launcher_pid"
    wait_job
  else
    wait_job stop
  fi
  [[ $sig == INT ]] && expect_rc 130 || expect_rc 143
  expect_err "uavcov run: SIG$sig received; stopping every process"
  expect_file term.monitor term.uav-1 term.uav-2 term.world
  expect_summary
done

# A child that ignores SIGTERM is killed 5 s later...
new_case stubborn_child stubborn
launcher_pid=""
launch_background --out out
if wait_fifo 4 ready; then
  kill -INT "$launcher_pid"
  wait_job
else
  wait_job stop
fi
expect_rc 130
expect_err "uavcov run: uav 2 did not stop within 5 s of SIGTERM; killed"
expect_file term.monitor term.uav-1 term.world
expect_no_file term.uav-2
expect_summary

# ... or at once on a second Ctrl-C.
new_case second_interrupt stubborn
launcher_pid=""
launch_background --out out
if wait_fifo 4 ready; then
  kill -INT "$launcher_pid"
  wait_fifo 3 term  # the others have stopped; uav 2 is what the launcher still waits for
  kill -INT "$launcher_pid"
  wait_job
else
  wait_job stop
fi
expect_rc 130
expect_err "uavcov run: uav 2 killed (interrupted again)"
expect_no_err "did not stop within"

# --timeout bounds the whole run.
new_case timeout interrupt
launch --out out --timeout 1
expect_rc 1
expect_err "uavcov run: the run did not end within --timeout; stopping it"
expect_file term.monitor term.uav-1 term.uav-2 term.world

# (d) A bad scenario: exit 2 with the loader's message, and nothing started (not even fastdds).
new_case bad_scenario happy
sed 's/vmax: 1.0/vmax: -1/' "$fig9" > bad.yaml
launch bad.yaml
expect_rc 2
expect_err "bad.yaml:14: uav.vmax: expected a number in (0, 10000] (m/s)"
launch --set uav.vmax=-2
expect_rc 2
expect_err "--set uav.vmax=-2: uav.vmax"
launch missing.yaml
expect_rc 2
expect_err "missing.yaml"
launch "$fig9" --mode warp
expect_rc 2
launch "$fig9" --rate -1
expect_rc 2
launch "$fig9" --transport carrier-pigeon
expect_rc 2
launch "$fig9" --no-such-option
expect_rc 2
expect_nothing_started

# After the world ends, UAVs get 10 s to leave, then SIGTERM, then SIGKILL 3 s later; the run
# still succeeds.
new_case uavs_linger linger
launch --out out
expect_rc 0
expect_file term.uav-1
expect_no_file term.uav-2
expect_err "uavcov run: uav 1 still running 10 s after the world ended; stopping it"
expect_err "uavcov run: uav 2 ignored SIGTERM; killed"
expect_summary

# --quiet on success: the summary and nothing else.
new_case quiet happy
launch --quiet --out out
expect_rc 0
expect_summary
[[ ! -s $dir/stderr ]] || fail "stderr not empty"

# The monitor exits 0 without a report; a report.json left by an earlier run does not count.
new_case no_report no_report
mkdir -p out
echo '{"schema": "uavcov.report/2"}' > out/report.json
touch -d '2020-01-01' out/report.json
launch --out out
expect_rc 1
expect_err "uavcov run: the monitor ended without writing out/report.json"

# Without --no-plots the run reads the monitor's folder back to draw its plots: a folder with
# only report.json is an incomplete report, and the run says which file is missing.
new_case plots_need_the_folder happy
UAVCOV_BIN_DIR=$bin_dir PATH="$fakes/path:$PATH" timeout 60 "$uavcov" run --out out \
  >"$dir/stdout" 2>"$dir/stderr" 3>&-
rc=$?
expect_rc 1
expect_summary
expect_err "uavcov run: out/visits.csv: cannot read"

# `fastdds shm clean` failing is a warning; the run goes on.
new_case shm_clean_fails shm_fails
launch --out out
expect_rc 0
expect_err "uavcov run: warning: 'fastdds shm clean' failed (exit 1)"
expect_err "  fastdds: cannot clean"
expect_summary

# No children where the launcher looks for them.
new_case missing_children happy
bin_dir=$dir/nothing
launch --out out
expect_rc 1
expect_err "cannot run $dir/nothing/uavcov-monitor"
expect_nothing_started

# On a terminal the monitor's progress is a live line redrawn in place (script(1) gives a pty).
if script -qec true /dev/null >/dev/null 2>&1; then
  new_case terminal happy
  UAVCOV_BIN_DIR=$bin_dir PATH="$fakes/path:$PATH" timeout 60 \
    script -qec "'$uavcov' run --no-plots --out out" /dev/null >"$dir/stderr" 2>&1 3>&- </dev/null
  rc=$?
  cp "$dir/stderr" "$dir/stdout"
  expect_rc 0
  expect_err $'\r\033[K[monitor] progress 3'
  expect_out "max revisit time tau = 42.5 s"
else
  echo "skip [terminal]: script(1) cannot open a pseudo-terminal here"
fi

end_case
if ((failures > 0)); then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "all launcher checks passed"
