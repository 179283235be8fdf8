#!/usr/bin/env bash
# hf-train bench on a tiny pack: ours, RTrees and XGBoost hist all train, and the figures are sane.
#   bench_peers.sh <bin> <fixtures>
set -euo pipefail
bin=$1 fixtures=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/hf-train" bench --train "$fixtures/pack.h5" --test "$fixtures/pack.h5" --trees 2 --max-depth 5 --features 10 \
  --pixels-per-image 100 --scoring-sample-sweep 0 50 --tree-sweep 3 --xgb-subsample 0.8 --xgb-colsample-bynode 0.5 \
  --json "$work/bench.json" > "$work/table.txt"
for want in 'XGBoost hist' 'cv::ml::RTrees' 'training-time ratio strongest peer / ours' 'max_scoring_samples      50' 'trees   3'; do
  grep -qF -- "$want" "$work/table.txt" || { echo "FAIL: the table lacks '$want'"; cat "$work/table.txt"; exit 1; }
done
python3 - "$work/bench.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
def check(cond, what):
    if not cond:
        sys.exit(f"FAIL: {what}")
for peer in ("ours", "opencv", "xgboost"):
    for k in ("mean_class_accuracy", "pixel_accuracy"):
        a = r[f"{peer}_accuracy"][k]
        check(0 < a <= 1, f"{peer} {k} = {a}")
check(r["xgboost_trees_grown"] >= 2 * 2, "XGBoost grows a tree per class per parallel tree")
check(r["xgboost_model_file_bytes"] > 0 and r["xgboost_train_cpu_seconds_one_core"] > 0, "XGBoost's size and time")
check(r["strongest_peer_one_core"] in ("xgboost", "opencv"), "a strongest peer")
best = min(r["xgboost_train_cpu_seconds_one_core"], r["opencv_train_cpu_seconds"])
check(abs(r["train_cpu_time_ratio_strongest_peer_over_ours_one_core"] - best / r["ours_train_cpu_seconds_one_core"]) < 1e-9,
      "the one-core ratio is the faster peer's CPU time over ours")
check([row["max_scoring_samples"] for row in r["ours_scoring_sample_sweep"]] == [0, 50], "the scoring-sample sweep")
check([row["trees"] for row in r["ours_tree_sweep"]] == [3], "the tree sweep")
row = r["ours_tree_sweep"][0]
check(row["train_seconds_all_cores"] > 0 and abs(row["xgboost_over_ours_cpu_one_core"] * row["train_cpu_seconds_one_core"]
      - r["xgboost_train_cpu_seconds_one_core"]) < 1e-6, "the tree sweep's all-core time and its ratio against XGBoost")
acc, xacc = row["accuracy"], r["xgboost_accuracy"]
check(row["at_least_xgboost_accuracy"] == (acc["mean_class_accuracy"] >= xacc["mean_class_accuracy"]
      and acc["pixel_accuracy"] >= xacc["pixel_accuracy"]), "the sweep row's accuracy against XGBoost's")
check(r["xgboost_settings"]["subsample"] == 0.8 and r["xgboost_settings"]["colsample_bynode"] == 0.5, "XGBoost's flags reach it")
PY
echo "ok: three peers, ratios and sweeps"
