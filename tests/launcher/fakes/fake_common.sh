# Shared by the fake children of launcher_test.sh: they never touch DDS, they only record what
# the launcher did to them. FAKE_DIR is the case's folder; FAKE_CASE says how to behave.
#   $FAKE_DIR/started.NAME  written on start        $FAKE_DIR/args.NAME  the arguments, one a line
#   $FAKE_DIR/term.NAME     written on SIGTERM      $FAKE_DIR/ready      a FIFO: "NAME PPID" once
#                                                   the SIGTERM trap is in place, "NAME term"
#                                                   when SIGTERM came
# NAME is world, monitor or uav-N.
set -u
: "${FAKE_DIR:?fake child run without FAKE_DIR}"
FAKE_CASE=${FAKE_CASE:-happy}

fake_start() {
  local role=$1
  shift
  name=$role
  local previous=""
  for a in "$@"; do
    [[ $previous == --id ]] && name="uav-$a"
    previous=$a
  done
  printf '%s\n' "$@" > "$FAKE_DIR/args.$name"
  : > "$FAKE_DIR/started.$name"
}

# Never blocks: the test holds the FIFO open for reading and writing for the whole case.
fake_ready() { echo "$name $PPID" > "$FAKE_DIR/ready"; }

# Installs the SIGTERM trap (running on_term first), says ready, and waits for the signal.
# `sleep & wait` rather than `sleep`: bash runs a trap only once the foreground command is done.
fake_wait_for_term() {
  trap 'echo TERM > "$FAKE_DIR/term.$name"; on_term; kill "$sleeper" 2>/dev/null
        echo "$name term" > "$FAKE_DIR/ready"; exit 0' TERM
  sleep 120 &
  sleeper=$!
  fake_ready
  wait "$sleeper"
  echo "$name: no SIGTERM within 120 s" >&2
  exit 1
}

on_term() { :; }

# Value of option $1 among the remaining arguments.
fake_option() {
  local wanted=$1
  shift
  local previous=""
  for a in "$@"; do
    [[ $previous == "$wanted" ]] && { echo "$a"; return; }
    previous=$a
  done
}
