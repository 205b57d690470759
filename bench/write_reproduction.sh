#!/usr/bin/env bash
# Writes docs/REPRODUCTION.md and docs/reproduction/ from an analyze report of every plan
# (bench/reproduce.sh quick calls it): a header, the research's claims as the report measured
# them, then the report's sections with their figures and data.
# Usage: bench/write_reproduction.sh REPORT_DIR PROFILE SECONDS
# With SETTLE_REPORT=DIR (an analyze report of bench/results/settle/*, the settle profile), its
# claims come first, and its sections (with their figures and data) replace the profile's for
# the plans it has: the settle data decide where a settle plan exists.
set -euo pipefail
cd "$(dirname "$0")/.."
report=${1:?usage: bench/write_reproduction.sh REPORT_DIR PROFILE SECONDS}
profile=${2:?profile}
seconds=${3:?seconds}
[ -f "$report/report.md" ] || { echo "write_reproduction: no $report/report.md" >&2; exit 2; }
settle=${SETTLE_REPORT:-}
[ -z "$settle" ] || [ -f "$settle/report.md" ] || { echo "write_reproduction: no $settle/report.md" >&2; exit 2; }
doc=docs/REPRODUCTION.md
files=docs/reproduction
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/files"
# the profile's files, then the settle report's in place of the same figure's
for dir in "$report" $settle; do
  for f in "$dir"/*.png "$dir"/*.csv "$dir"/*.gp; do [ -e "$f" ] && cp "$f" "$tmp/files/"; done
done
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
# The plans' collisions and CPU-seconds, from the report's "points finished (...)" lines.
totals=$(sed -n 's/.*points finished (\([0-9.e+]*\) M collisions, \([0-9.e+]*\) CPU-seconds).*/\1 \2/p' "$report/report.md" |
  awk '{c += $1; s += $2} END {printf "%.0f M collisions, %.0f CPU-seconds", c, s}')

# A report's claim blocks: from a claim's bold first line to its section's warnings or end.
claims() { awk '/^\*\*The (research.s claim|exact result)/ {on = 1} /^> warning|^## / {on = 0} on' "$1"; }
# A report without the sections the settle report has (matched by "## ID:").
without_settle() {
  awk -v settle="$settle/report.md" '
    BEGIN { while ((getline line < settle) > 0) if (line ~ /^## /) { split(line, w, ":"); have[w[1]] = 1 } }
    /^## / { split($0, w, ":"); skip = (w[1] in have) }
    !skip' "$1"
}
# The report's sections, a settle section in place of the profile's where there is one.
sections() {
  awk -v settle="${settle:+$settle/report.md}" '
    BEGIN {
      if (settle != "")
        while ((getline line < settle) > 0) {
          if (line ~ /^## /) { split(line, w, ":"); id = w[1] }
          if (id != "") text[id] = text[id] line "\n"
        }
    }
    /^## / { split($0, w, ":"); started = 1; skip = (w[1] in text); if (skip) printf "%s", text[w[1]] }
    started && !skip' "$1" |
    sed -E 's#\]\(([^)]+\.png)\)#](reproduction/\1)#; s#^Data: `([^`]+)`, plot script: `([^`]+)`#Data: `reproduction/\1`, plot script: `reproduction/\2`#'
}

{
  cat <<EOF
# Reproducing the research: the \`$profile\` profile, and the \`settle\` profile where it decides

Every figure and table of [docs/MODEL.md](MODEL.md) section 4, and the equilibrium check of
section 5, from \`sweep\` + \`analyze\` with the \`$profile\` profile of \`assets/plans/\`. This file
is written by the command that makes its numbers (do not edit it by hand):

\`\`\`sh
bench/reproduce.sh $profile sweeps/$profile   # for each plan: vibropiston sweep PLAN --profile $profile --out sweeps/$profile/PLAN
                                    # then vibropiston analyze sweeps/$profile/* --out sweeps/$profile/report, then this file
\`\`\`

Made $(date -u +%Y-%m-%d) on $(nproc) cores ($cpu): $totals in all for the \`$profile\`
profile (each section gives its plan's share); this call took $seconds s of wall-clock time
(points already finished in its output directory are not run again). The figures and data are
\`docs/reproduction/*\`, copied from the reports. How the numbers are made (fits, the two
derivatives dL/dM, effective temperatures, errors) is in [\`OUTPUT.md\`](OUTPUT.md). Every point
keeps the column dilute by choosing its own \`v_W\` (USAGE.md, "Dilution"); results are in the
scaled units \`L* = L g0/v_W^2\`, temperatures in \`m v_W^2\`. Errors are one standard error;
every number derived from \`dL/dM\` also carries a systematic error (\`v ± stat ± sys\`, a bound:
OUTPUT.md, "Systematic errors"). A claim the research made sharply is tested as stated, at
95% on the total error, with no margin of the program's own: it holds, or the data exclude it
(OUTPUT.md, "The research's claims measured").

EOF
  if [ -n "$settle" ]; then
    settle_plans=$(sed -n 's/^Plan `\([^`]*\)`, profile `settle`, \(.*\)\.$/`\1` (\2)/p' "$settle/report.md" |
      paste -sd';' - | sed 's/;/; /g')
    cat <<EOF
## The research's claims at the \`settle\` profile's precision

The \`settle\` profile (\`bench/settle.sh\`, its sweeps in \`bench/results/settle/\`, its report
and \`analysis.json\` in \`bench/results/settle_report/\`) runs each point to a target error on
wider and denser mass grids; finished so far: $settle_plans. Its sections below replace the
\`$profile\` profile's. Where the two derivatives differ, the method check (synthetic sweeps
from stand-in laws that fit the data) says which one the result rests on.

EOF
    claims "$settle/report.md"
    echo
    without_settle "$report/report.md" > "$tmp/profile_only.md"
  else
    cp "$report/report.md" "$tmp/profile_only.md"
  fi
  cat <<EOF
## The research's claims at the \`$profile\` profile's precision

Each with the research's fitted law \`L* = A ln(1 + B m/M)\` ("fit") and with the model-free
derivative ("model-free"); for the plans the \`settle\` profile has, its claims above decide.

EOF
  claims "$tmp/profile_only.md" > "$tmp/profile_claims.md"
  if [ -s "$tmp/profile_claims.md" ]; then cat "$tmp/profile_claims.md"; else echo "(none: every claim's plan has its settle section)"; fi
  echo
  sections "$report/report.md"
} > "$tmp/REPRODUCTION.md"
rm -rf "$files"
mkdir -p "$files"
cp "$tmp"/files/* "$files/"
mv "$tmp/REPRODUCTION.md" "$doc"
echo "wrote $doc and $files/ ($(ls "$files" | wc -l) files)"
