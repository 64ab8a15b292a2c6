#!/bin/sh
# The Journee (1992) Wigley comparison (docs/compare.md): STF strip theory (seakeep rao) for
# Wigley hulls I, III and IV against the model tests, one report with heave, pitch, exciting
# forces and coefficients per hull and Froude number.
#   tools/journee_compare.sh [REPORTDIR]      (default: journee_report)
# Needs a built seakeep (SEAKEEP=path, default build/cli/seakeep). The rao outputs are kept in
# REPORTDIR/predicted/.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
seakeep=${SEAKEEP:-$root/build/cli/seakeep}
report=${1:-journee_report}
work=$report/predicted  # the rao outputs stay with the report they explain
set --
for hull in 3 4 1; do
  "$seakeep" rao "$root/examples/journee/wigley$hull.toml" -o "$work/wigley$hull"
  set -- "$@" --predicted "$work/wigley$hull" --measured "$root/examples/journee/wigley${hull}_journee1992.csv"
done
"$seakeep" compare "$@" -o "$report" --title "Wigley hulls of Journee (1992): seakeep STF strip theory against model tests"
