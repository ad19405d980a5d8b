#!/usr/bin/env bash
# GIVEN the shipped scenarios and docs/results.md WHEN `uavcov paper` regenerates every table of
# the document in process (every core, no plots) THEN the document it writes is the checked-in
# one, byte for byte; otherwise the test fails and prints the diff (then run
# `build/bin/uavcov paper --update --no-plots` and commit docs/results.md).
# AND a document whose generated block was edited by hand is told apart (the check is not blind).
#   paper_tables_test.sh BIN_DIR PROJECT_SOURCE_DIR
set -euo pipefail
bin=$(readlink -f "$1"); src=$(readlink -f "$2")
dir=$(mktemp -d "${TMPDIR:-/tmp}/uavcov-paper.XXXXXX")
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

doc=$src/docs/results.md
SECONDS=0
"$bin/uavcov" paper --out "$dir/out" --no-plots --results "$doc" -q >"$dir/stdout" 2>"$dir/stderr" ||
  fail "uavcov paper failed: $(cat "$dir/stderr")"
cat "$dir/stdout"
echo "uavcov paper took ${SECONDS} s (wall)"
if ! diff -u "$doc" "$dir/out/results.md" >"$dir/diff"; then
  cat "$dir/diff"
  fail "docs/results.md differs from what 'uavcov paper' generates (diff above: - checked in, + generated).
Regenerate with: build/bin/uavcov paper --update --no-plots"
fi
[[ $(ls "$dir/out/tables" | wc -l) -ge 17 ]] || fail "fewer tables than docs/results.md has blocks"

# Negative control, without running the missions again: a hand edit inside a block makes the
# regenerated document differ, and broken markers are refused before any mission runs.
sed '0,/^| ours | \*\*/s//| ours | **9/' "$doc" >"$dir/edited.md"
! cmp -s "$dir/edited.md" "$doc" || fail "the negative control did not edit the document"
python3 - "$dir/edited.md" "$dir/out/tables" <<'PY' || fail "a hand-edited table was not told apart"
import pathlib, re, sys
edited = pathlib.Path(sys.argv[1]).read_text()
tables = pathlib.Path(sys.argv[2])
blocks = dict(re.findall(r"<!-- BEGIN uavcov paper: (\S+) -->\n(.*?)<!-- END uavcov paper: \1 -->", edited, re.S))
differing = [i for i, text in blocks.items() if text != (tables / f"{i}.md").read_text()]
assert differing == ["fig6"], differing
print("hand edit of", differing, "told apart")
PY
grep -v "END uavcov paper: fig9 -->" "$doc" >"$dir/broken.md"
rc=0
"$bin/uavcov" paper --out "$dir/broken" --no-plots --results "$dir/broken.md" -q >/dev/null 2>"$dir/broken.err" || rc=$?
[[ $rc == 2 ]] || fail "broken markers: exit $rc, expected 2"
grep -q "broken.md:[0-9]*: block 'fig10' begins inside block 'fig9'" "$dir/broken.err" ||
  fail "broken markers: unclear message: $(cat "$dir/broken.err")"
[[ ! -e $dir/broken/tables ]] || fail "broken markers: missions ran anyway"
echo "paper tables test passed"
