#!/usr/bin/env bash
# GIVEN report folders of `uavcov sim` (known paths; unknown paths with a loss) and the report the
# launcher test's fake monitor writes WHEN each is checked against docs/report.schema.json and
# docs/report.md THEN report.json validates (integers written as integers, each number with at
# most its key's decimals) and every CSV has the columns docs/report.md documents;
# AND mutated reports (a number as arithmetic leaves it, a count written 3.0, a key missing, an
# undocumented key, a renamed CSV column) are refused: the check is not blind.
source "$(dirname "$0")/common.sh"

check() { "$py" "$here/check_report.py" "$src/docs/report.schema.json" "$src/docs/report.md" "$@"; }

"$uavcov" sim "$src/scenarios/fig9.yaml" --seed 3 --out "$work/known" -q --no-plots >/dev/null
"$uavcov" sim "$src/scenarios/random_walk.yaml" --seed 1 --out "$work/unknown" -q --no-plots >/dev/null
"$py" -c "import json,sys; assert json.load(open(sys.argv[1]))['search']['losses'] > 0" \
  "$work/unknown/report.json" || fail "random_walk seed 1 lost no target: pick a seed with a loss"
check "$work/known" "$work/unknown" || fail "a report of uavcov sim does not validate"

# The fake monitor's report (tests/launcher) is the summary the launcher reads: it must be a
# report of this schema too (its CSVs borrowed, since the fake writes only report.json).
mkdir "$work/fake"
FAKE_DIR=$work FAKE_CASE=happy bash "$src/tests/launcher/fakes/uavcov-monitor" --out "$work/fake" 2>/dev/null
cp "$work/known"/*.csv "$work/fake/"
check "$work/fake" || fail "the launcher test's fake report does not validate"

mutate() {  # mutate NAME PYTHON: a copy of the known-paths folder with report.json text edited
  cp -r "$work/known" "$work/$1"
  "$py" - "$work/$1/report.json" "$2" <<'PY'
import re, sys
path, edit = sys.argv[1], sys.argv[2]
text = open(path).read()
edited = eval(edit)
assert edited != text, "the mutation changed nothing"
open(path, "w").write(edited)
PY
}
mutate long-number 're.sub(r"\"max_revisit_s\": [0-9.]+", "\"max_revisit_s\": 63.69999999999999", text)'
mutate count-as-float 'text.replace("\"ticks_recorded\": 5001", "\"ticks_recorded\": 5001.0")'
mutate key-missing 're.sub(r"  \"occluded_moments\": 0,\n", "", text)'
mutate undocumented-key 'text.replace("\"schema\"", "\"undocumented\": 1,\n  \"schema\"", 1)'
cp -r "$work/known" "$work/renamed-column"
sed -i '1s/length_s/len_s/' "$work/renamed-column/gaps.csv"
check --expect-invalid "$work"/{long-number,count-as-float,key-missing,undocumented-key,renamed-column} ||
  fail "a broken report was accepted"
echo "report schema test passed"
