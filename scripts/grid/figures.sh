#!/usr/bin/env bash
# Draws the grid's figures from its CSVs: for every FIGURE among OUT/runs/FIGURE_SERIES_sSEED.csv
# (the manifest's run names, scripts/grid/manifest.sh), OUT/FIGURE.png and the final-point table
# OUT/FIGURE.md by udil-curves, one curve (mean and standard error over the seeds) per SERIES.
#   scripts/grid/figures.sh OUT [build-dir]
set -euo pipefail
out="${1:?usage: figures.sh OUT [build-dir]}"
build="${2:-build}"
curves="$build/examples/curves/udil-curves"
[[ -x "$curves" ]] || { echo "figures.sh: $curves not built" >&2; exit 1; }
shopt -s nullglob
csvs=("$out"/runs/*_s[0-9]*.csv)
[[ ${#csvs[@]} -gt 0 ]] || { echo "figures.sh: no run CSVs in $out/runs" >&2; exit 1; }

# FIGURE SERIES per CSV, from its name.
names() {
  local csv name
  for csv in "${csvs[@]}"; do
    name=$(basename "$csv" .csv)
    name="${name%_s*}"
    echo "${name%_*} ${name##*_}"
  done | LC_ALL=C sort -u
}

title_of() {  # FIGURE -> title, y label
  local figure="$1" arena="" learner expert
  if [[ "$figure" == sweep_* ]]; then arena=" (sweep arena)"; figure="${figure#sweep_}"; fi
  learner="${figure%%_from_*}"
  expert="${figure#*_from_}"
  echo "$learner from ${expert}'s demonstrations$arena"
}

for figure in $(names | cut -d' ' -f1 | uniq); do
  series=()
  for name in $(names | awk -v f="$figure" '$1 == f { print $2 }'); do
    files=$(printf '%s\n' "$out/runs/${figure}_${name}"_s[0-9]*.csv | paste -sd, -)
    series+=(--series "$name=$files")
  done
  if [[ "$figure" == sweep_* ]]; then
    y_label="score (fraction of blocks in the goal zone)"
  else
    y_label="distance travelled in +x, m"
  fi
  "$curves" --title "$(title_of "$figure")" --x-label "learner env steps" --y-label "$y_label" \
    --png "$out/$figure.png" --markdown "$out/$figure.md" "${series[@]}"
  echo "figure: $out/$figure.png, $out/$figure.md ($(( ${#series[@]} / 2 )) series)"
done
