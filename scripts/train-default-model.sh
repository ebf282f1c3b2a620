#!/usr/bin/env bash
# Trains the shipped default model (assets/models/default) from the Bandai Namco data with the
# project's own commands, the way MODEL.md records it. About an hour on 2 CPU cores.
#   scripts/train-default-model.sh WORK_DIR      (WORK_DIR gets the data, checkpoints and logs)
# Every stage stops cleanly at its time budget with a checkpoint; re-running the script resumes
# each stage where it stopped. The finished parts are then copied into assets/models/default.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(realpath -m "${1:?usage: $0 WORK_DIR}")
momask=${MOMASK:-"$root/build/app/momask"}
source "$root/scripts/dataset-for-training.sh"

model="$work/default"
stage() {   # stage NAME STEPS MINUTES CONFIG
    local resume=()
    [ -d "$model/training/$1/latest" ] && resume=(--resume)
    "$momask" train "$1" --data "$work/ds" --model "$model" --steps "$2" --minutes "$3" --config "$4" "${resume[@]}" \
        2>&1 | tee -a "$work/$1.log"
}
stage tokenizer 900 40 '{"training": {"warmup_steps": 100, "validate_every": 300, "log_every": 25}}'
stage transformer 1200 40 '{"training": {"learning_rate": 3e-4, "warmup_steps": 100, "validate_every": 300, "log_every": 25}}'
stage refiner 1500 6 '{"training": {"warmup_steps": 100, "validate_every": 500, "log_every": 50}}'

out="$root/assets/models/default"
mkdir -p "$out"
for f in config.json stats.safetensors tokenizer.model tokenizer.safetensors transformer.safetensors \
         text_encoder.safetensors text_encoder.json refiner.safetensors; do
    [ -f "$model/$f" ] && cp "$model/$f" "$out/$f"
done
ls -l "$out"
