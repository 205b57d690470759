#!/usr/bin/env bash
# Writes docs/REPRODUCTION.md and docs/reproduction/ from an analyze report of every plan
# (bench/reproduce.sh quick calls it): a header, the research's conclusions as the report
# tested them, then the report's sections with their figures and data.
# Usage: bench/write_reproduction.sh REPORT_DIR PROFILE SECONDS
# With SETTLE_REPORT=DIR (an analyze report of bench/results/settle/*, the settle profile), its
# conclusions and method checks come first, as the settled verdicts.
set -euo pipefail
cd "$(dirname "$0")/.."
report=${1:?usage: bench/write_reproduction.sh REPORT_DIR PROFILE SECONDS}
profile=${2:?profile}
seconds=${3:?seconds}
[ -f "$report/report.md" ] || { echo "write_reproduction: no $report/report.md" >&2; exit 2; }
doc=docs/REPRODUCTION.md
files=docs/reproduction
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/files"
for f in "$report"/*.png "$report"/*.csv "$report"/*.gp; do [ -e "$f" ] && cp "$f" "$tmp/files/"; done
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
# The plans' collisions and CPU-seconds, from the report's "points finished (...)" lines.
totals=$(sed -n 's/.*points finished (\([0-9.e+]*\) M collisions, \([0-9.e+]*\) CPU-seconds).*/\1 \2/p' "$report/report.md" |
  awk '{c += $1; s += $2} END {printf "%.0f M collisions, %.0f CPU-seconds", c, s}')
{
  cat <<EOF
# Reproducing the research: the \`$profile\` profile

Every figure and table of [docs/MODEL.md](MODEL.md) section 4, and the equilibrium check of
section 5, from \`sweep\` + \`analyze\` with the \`$profile\` profile of \`assets/plans/\`. This file
is written by the command that makes its numbers (do not edit it by hand):

\`\`\`sh
bench/reproduce.sh $profile sweeps/$profile   # for each plan: vibropiston sweep PLAN --profile $profile --out sweeps/$profile/PLAN
                                    # then vibropiston analyze sweeps/$profile/* --out sweeps/$profile/report, then this file
\`\`\`

Made $(date -u +%Y-%m-%d) on $(nproc) cores ($cpu): $totals in all (each
section gives its plan's share); this call took $seconds s of wall-clock time (points already
finished in its output directory are not run again). The figures and data are
\`docs/reproduction/*\`, copied from the report. How the numbers are made (fits, the two
derivatives dL/dM, effective temperatures, errors) is in [\`OUTPUT.md\`](OUTPUT.md). Every point
keeps the column dilute by choosing its own \`v_W\` (USAGE.md, "Dilution"); results are in the
scaled units \`L* = L g0/v_W^2\`, temperatures in \`m v_W^2\`. Errors are one standard error;
every number derived from \`dL/dM\` also carries a systematic error (\`v ± stat ± sys\`), and
each verdict (holds, does not hold, undecided at this precision) rests on the total error
(OUTPUT.md, "Systematic errors" and "Verdicts").

EOF
  if [ -n "${SETTLE_REPORT:-}" ]; then
    settle_plans=$(sed -n 's/^Plan `\([^`]*\)`, profile `settle`, \(.*\)\.$/`\1` (\2)/p' "$SETTLE_REPORT/report.md" |
      paste -sd';' - | sed 's/;/; /g')
    cat <<EOF
## The research's conclusions at the \`settle\` profile's precision

The \`settle\` profile (\`bench/settle.sh\`, outputs in \`bench/results/settle/\`) runs each
point to a target error on wider and denser mass grids, to decide the verdicts; finished so
far: $settle_plans. Each verdict is on the total error; where the two derivatives differ, the
method check (synthetic sweeps from stand-in laws that fit the data) says which one the
result rests on.

EOF
    grep -E '^(\*\*The research.s conclusion|Fluctuation-dissipation check|Joint test|The b.s, and so|- .*Method check)' "$SETTLE_REPORT/report.md" |
      sed -E 's/^- //; s/^/- /'
    echo
  fi
  cat <<EOF
## The research's conclusions at the \`$profile\` profile's precision

Each with the research's fitted law \`L* = A ln(1 + B m/M)\` ("fit") and with the model-free
derivative ("model-free"), each judged on its total error; the numbers are in the sections
below.

EOF
  grep -E '^(\*\*The research.s conclusion|Fluctuation-dissipation check)' "$report/report.md" | sed 's/^/- /' ||
    echo "- (no conclusion lines in this report)"
  echo
  # The report's sections, with their files under reproduction/.
  sed -n '/^## /,$p' "$report/report.md" |
    sed -E 's#\]\(([^)]+\.png)\)#](reproduction/\1)#; s#^Data: `([^`]+)`, plot script: `([^`]+)`#Data: `reproduction/\1`, plot script: `reproduction/\2`#'
} > "$tmp/REPRODUCTION.md"
rm -rf "$files"
mkdir -p "$files"
cp "$tmp"/files/* "$files/"
mv "$tmp/REPRODUCTION.md" "$doc"
echo "wrote $doc and $files/ ($(ls "$files" | wc -l) files)"
