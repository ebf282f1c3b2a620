#!/usr/bin/env bash
# The benchmark table of docs/RESULTS.md, from a clean clone after scripts/build.sh:
#   scripts/benchmark.sh WORK_DIR [REPEATS]
# builds the dataset into WORK_DIR when needed, trains the ablation models there when absent
# (scripts/train-ablations.sh, about 35 minutes on 2 cores; resumable), then runs `momask eval
# benchmark` on the test split with the shipped evaluator for the shipped default model and the
# ablations, writing WORK_DIR/benchmark.{json,md}. The full-scale ablation is a generated row when
# its transformer was trained (FULLSCALE_TRANSFORMER=1), else a tokenizer row only.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(realpath -m "${1:?usage: $0 WORK_DIR [REPEATS]}")
repeats=${2:-3}
momask=${MOMASK:-"$root/build/app/momask"}
source "$root/scripts/dataset-for-training.sh"
[ -f "$work/fullscale/tokenizer.safetensors" ] && [ -f "$work/incontext/transformer.safetensors" ] ||
    MOMASK="$momask" bash "$root/scripts/train-ablations.sh" "$work"
fullscale=(--tokenizer "Full-scale residual VQ (Table 4 D)=$work/fullscale")
[ -f "$work/fullscale/transformer.safetensors" ] && fullscale=(--model "Full-scale residual VQ (Table 4 D)=$work/fullscale")

"$momask" eval benchmark --data "$work/ds" --evaluator "$root/assets/models/evaluator" --repeats "$repeats" \
    --model "MoMask++ cross-attention (default)=$root/assets/models/default" \
    --model "MoMask++ in-context=$work/incontext" \
    "${fullscale[@]}" \
    --json "$work/benchmark.json" --report "$work/benchmark.md" 2>&1 | tee "$work/benchmark.log"
