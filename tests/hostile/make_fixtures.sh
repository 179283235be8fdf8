#!/usr/bin/env bash
# The inputs every hostile case may use, made once by the tools themselves into <dir>:
#   pack.h5        4 synthetic frames (ICVL camera), part labels
#   model.h5       a 2-tree forest of depth 4 trained on pack.h5
#   pred.h5        its predictions on pack.h5; pred.txt the community text beside it
#   synth.toml     a valid hf-label synth configuration
# A case runs in its own copy of <dir> (run_case.sh), so no case can spoil another's inputs.
set -euo pipefail
bin=$1 dir=$2
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir"
"$bin/hf-label" synth --camera icvl --frames 4 --seed 1 --out pack.h5 >/dev/null
"$bin/hf-train" rdf --data pack.h5 --trees 2 --max-depth 4 --seed 1 --out model.h5 >/dev/null
"$bin/hf-predict" --model model.h5 --data pack.h5 --out pred.h5 --text pred.txt >/dev/null
cat > synth.toml <<'TOML'
camera = "icvl"
forearm = true
TOML
echo "fixtures in $dir: $(ls | tr '\n' ' ')"
