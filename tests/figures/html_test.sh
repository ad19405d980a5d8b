#!/usr/bin/env bash
# GIVEN report folders from a plain `uavcov sim` (which draws its plots), from `uavcov sim
# --no-plots` (before and after `uavcov report` draws them) and from `uavcov figure` WHEN each
# report.html is loaded in headless Chromium without network THEN there is no console error or
# failed load, the tau table is in the DOM and shows the run's tau, the plot is on the page after
# a plain `uavcov sim` (a screenshot of it shows the plot's colours), and with unknown paths the
# table of losses is there with one row per loss; the page `uavcov report` makes from the folder
# is the one the run wrote from memory; and a page with a deliberate error is caught (the check
# is not blind).
source "$(dirname "$0")/common.sh"

check_page() { "$src/tools/isolated" "$py" "$here/check_html.py" "$@" || fail "page check failed: $*"; }

# A plain `uavcov sim`: the plots are drawn and the page shows them.
run=$work/run
"$uavcov" sim "$src/scenarios/fig9.yaml" --set duration=60 --out "$run" -q >/dev/null || fail "uavcov sim failed"
tau=$("$py" -c "import json,sys; print('%.1f s' % json.load(open(sys.argv[1]))['max_revisit_s'])" "$run/report.json")
check_images "$run/snapshots.png" "$run/snapshots.svg"
check_page "$run/report.html" --selector '#tau-table' --selector '#targets' --selector 'img' \
  --text "#tau=$tau" --screenshot "$work/screenshot.png"
"$py" "$here/check_screenshot.py" "$work/screenshot.png" || fail "the screenshot does not show the plot"
[[ -z ${UAVCOV_TEST_ARTIFACTS:-} ]] || cp "$work/screenshot.png" "$UAVCOV_TEST_ARTIFACTS/report-page-screenshot.png"
# The page `uavcov report` writes from the folder read back is the page written from memory.
cp "$run/report.html" "$work/from-memory.html"
"$uavcov" report "$run" --no-plots >/dev/null || fail "uavcov report --no-plots failed"
cmp "$work/from-memory.html" "$run/report.html" || fail "the page made from the folder differs from the run's"

# --no-plots: no plot, so no image may be referenced; `uavcov report` draws it afterwards.
bare=$work/bare
"$uavcov" sim "$src/scenarios/fig8.yaml" --set duration=60 --out "$bare" -q --no-plots >/dev/null
[[ ! -e $bare/snapshots.png ]] || fail "--no-plots drew the plots"
check_page "$bare/report.html" --selector '#tau-table' --selector '#targets'
grep -q '<img' "$bare/report.html" && fail "report.html links a plot that does not exist"
"$uavcov" report "$bare" >/dev/null || fail "uavcov report failed"
check_images "$bare/snapshots.png" "$bare/snapshots.svg"
check_page "$bare/report.html" --selector '#tau-table' --selector '#uavs' --selector 'img'

# Unknown paths: the page lists the losses of losses.csv (random_walk seed 1 has one, found again).
walk=$work/walk
"$uavcov" sim "$src/scenarios/random_walk.yaml" --seed 1 --out "$walk" -q --no-plots >/dev/null || fail "random_walk failed"
losses=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['search']['losses'])" "$walk/report.json")
found=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['search']['found_again'])" "$walk/report.json")
[[ $losses -ge 1 && $found -ge 1 ]] ||
  fail "random_walk seed 1 has $losses losses, $found found again: pick a seed with a loss found again"
check_page "$walk/report.html" --selector '#search' --selector '#losses' --text "#losses-count=$losses"
rows=$(grep -c '^<tr[^>]*><td>[0-9]' <(sed -n '/id="losses"/,/<\/table>/p' "$walk/report.html"))
[[ $rows -eq $losses ]] || fail "report.html lists $rows losses, report.json counts $losses"
# Known paths: no search section.
grep -q 'id="search"' "$bare/report.html" && fail "a run with known paths shows a search section"

"$uavcov" figure 9 --seeds 2 --duration 60 --out "$work/fig9" -q >/dev/null || fail "figure 9 failed"
check_page "$work/fig9/report.html" --selector '#tau-table' --selector 'img'

cat >"$work/broken.html" <<'HTML'
<!DOCTYPE html><html><head><link rel="icon" href="data:,"></head><body>
<img src="no-such-plot.png"><script>console.error("deliberate");</script></body></html>
HTML
check_page "$work/broken.html" --expect-errors
expect_exit 2 "not a report folder" -- "$uavcov" report "$work"
echo "html test passed"
