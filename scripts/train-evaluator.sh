#!/usr/bin/env bash
# Trains the shipped motion-text evaluator (assets/models/evaluator) from the Bandai Namco data with
# the project's own command, the way its MODEL.md records it. About 30 minutes on 2 CPU cores.
#   scripts/train-evaluator.sh WORK_DIR      (WORK_DIR gets the data, checkpoints and logs)
# Re-running resumes a stopped run. The finished files are then copied into assets/models/evaluator.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(realpath -m "${1:?usage: $0 WORK_DIR}")
momask=${MOMASK:-"$root/build/app/momask"}
source "$root/scripts/dataset-for-training.sh"

model="$work/evaluator"
resume=()
[ -d "$model/training/evaluator/latest" ] && resume=(--resume)
"$momask" train evaluator --data "$work/ds" --model "$model" --steps 500 --minutes 40 --batch 64 "${resume[@]}" \
    --config '{"training": {"warmup_steps": 50, "validate_every": 125, "log_every": 25, "validation_batches": 4}}' \
    2>&1 | tee -a "$work/evaluator.log"

out="$root/assets/models/evaluator"
mkdir -p "$out"
for f in config.json stats.safetensors tokenizer.model evaluator.safetensors; do cp "$model/$f" "$out/$f"; done
ls -l "$out"
