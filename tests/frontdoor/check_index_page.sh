#!/usr/bin/env bash
# The page of the figures: two chapters write their figure files to one folder (as the tour's
# programs do with --plot DIR), ./workbench plot DIR renders them and writes DIR/index.html. Every
# image the page links is on disk, one per figure file, the chapters in the lecture's order; and
# headless Chromium (Debian's package chromium, which ./workbench test installs) loads the page and
# finds every image (naturalWidth > 0, counted by the page's own script on <body>).
# Usage: check_index_page.sh WORKBENCH BIN_DIR WORK_DIR
set -euo pipefail
workbench="$1" bin="$2" work="$3"
fail() { echo "check_index_page: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"
dir="$work/figures"
for program in ch04_time_response ch05_stability; do
  CTL_PLOT_SCRIPT=/bin/true "$bin/$program" --brief --plot "$dir" > /dev/null || fail "$program --plot failed"
done
"$workbench" plot "$dir" > "$work/plot.log" 2>&1 || { cat "$work/plot.log" >&2; fail "./workbench plot failed"; }
page="$dir/index.html"
[ -f "$page" ] || fail "no $page"

# On disk: one image per figure file, each link relative and found.
figures=$(ls "$dir"/*.json | wc -l)
mapfile -t links < <(grep -o '<img src="[^"]*"' "$page" | sed 's/^<img src="//; s/"$//')
[ "${#links[@]}" -eq "$figures" ] || fail "${#links[@]} images on the page for $figures figure files"
for link in "${links[@]}"; do
  [[ "$link" != /* && "$link" != *:* ]] || fail "not a relative link: $link"
  [ -s "$dir/$link" ] || fail "the page links $link, which is not in $dir"
done
# The lecture's order: chapter 4 and its 図 4-1, then chapter 5 and its 図 5-1 (the grouping by
# section: tests/frontdoor/test_plot_script.py).
order=$(grep -o -E 'ch04_time_response|ch05_stability|<b>図 4-1</b>|<b>図 5-1</b>' "$page" | tr '\n' ' ')
[ "$order" = "ch04_time_response <b>図 4-1</b> ch05_stability <b>図 5-1</b> " ] || fail "order on the page: $order"

# In the browser: the page loads and every image is found.
command -v chromium > /dev/null || fail "chromium is not installed (./workbench test installs it; apt-get install chromium)"
dom=$(timeout 120 chromium --headless --no-sandbox --disable-gpu --user-data-dir="$work/chromium-profile" \
        --dump-dom "file://$(cd "$dir" && pwd)/index.html" 2> "$work/chromium.log") ||
  { tail -20 "$work/chromium.log" >&2; fail "chromium could not load the page"; }
body=$(grep -o '<body[^>]*>' <<< "$dom" || true)
[ "$body" = "<body data-images-found=\"$figures\" data-images-missing=\"0\">" ] ||
  fail "in chromium: '$body' (want $figures images found, 0 missing)"
echo "check_index_page: $figures figures, all found on disk and in chromium"
