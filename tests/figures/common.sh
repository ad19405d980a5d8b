# Shared by the tests of this folder: arguments, a scratch folder, and small assertions.
set -euo pipefail
uavcov=$1
src=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Debian's interpreter has python3-matplotlib; another python3 earlier on the PATH may not.
py=${UAVCOV_PYTHON:-$( [[ -x /usr/bin/python3 ]] && echo /usr/bin/python3 || echo python3 )}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }
# expect_exit CODE PATTERN -- COMMAND...: the command exits CODE and its stderr matches PATTERN.
expect_exit() {
  local code=$1 pattern=$2; shift 3
  local rc=0
  "$@" >"$work/expect.out" 2>"$work/expect.err" || rc=$?
  [[ $rc == "$code" ]] || fail "'$*' exited $rc, expected $code; stderr: $(cat "$work/expect.err")"
  grep -q -- "$pattern" "$work/expect.err" || fail "'$*': stderr lacks '$pattern': $(cat "$work/expect.err")"
}
# Valid images: the PNG signature and a decodable bitmap, an SVG that parses as XML.
check_images() { "$py" "$here/check_images.py" "$@" || fail "bad image among $*"; }
