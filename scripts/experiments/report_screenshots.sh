#!/usr/bin/env bash
# Screenshots of hf-eval's report in headless Chromium, for people to check what the pages look like:
# the demo's synthetic evaluation, the published ICVL results and the AR-glasses fingertips on CVAR.
#   scripts/experiments/report_screenshots.sh [DEMO_OUT] [OUT_DIR]
# DEMO_OUT: a scripts/demo output folder (default demo-out/); OUT_DIR: where the PNGs go (default
# eval/docs/). Needs Debian's chromium (apt-get install chromium; not installed by scripts/setup:
# it is large and only this script uses it) and ../shared/data for the two real-data pages.
# Running time: about a minute after the demo.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
BIN=${HANDFORGE_BUILD_DIR:-$ROOT/build}/bin
DEMO=${1:-$ROOT/demo-out}
OUT=${2:-$ROOT/eval/docs}
SHARED=${HANDFORGE_SHARED_DATA:-$ROOT/../shared/data}
command -v chromium >/dev/null || { echo "report_screenshots: needs chromium (apt-get install chromium)" >&2; exit 1; }
[ -f "$DEMO/rdf_pred.h5" ] || { echo "report_screenshots: $DEMO/rdf_pred.h5 missing: run scripts/demo first" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$OUT"
shot() {  # shot REPORT.html NAME HEIGHT
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1100,"$3" \
    --screenshot="$OUT/$2.png" "file://$1" 2>/dev/null
  echo "wrote $OUT/$2.png"
}
"$BIN/hf-eval" --dataset icvl --gt "$DEMO/synth_test.h5" --pred rdf="$DEMO/rdf_pred.h5" --out "$work/synth" >/dev/null
shot "$work/synth/report.html" report_synthetic 4000
if [ -d "$SHARED" ]; then
  D="$SHARED/icvl"; R="$D/results"
  "$BIN/hf-eval" --dataset icvl --gt "$D" --pred LRF="$R/CVPR14_LRF_Results.txt" --pred V2V-PoseNet="$R/CVPR18_ICVL_V2V_PoseNet.txt" \
    --out "$work/icvl" >/dev/null
  shot "$work/icvl/report.html" report_icvl_published 5200
  vis=()
  for f in "$SHARED"/cvar/P*/visible_fingertips.txt; do vis+=(--visibility "$f"); done
  "$BIN/hf-eval" --dataset cvar --gt "$SHARED/cvar" --pred ar-fingertips="$DEMO/cvar_fingertips.h5" "${vis[@]}" \
    --out "$work/cvar" >/dev/null
  shot "$work/cvar/report.html" report_cvar_fingertips 2600
fi
