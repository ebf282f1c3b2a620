#!/usr/bin/env bash
# Trains the shipped default model (assets/models/default) from the Bandai Namco data with the
# project's own commands, the way MODEL.md records it.
#   scripts/train-default-model.sh WORK_DIR                    (every stage: about 3 h on 2 CPU cores)
#   scripts/train-default-model.sh WORK_DIR --transformer-only (keeps the shipped motion tokenizer,
#       feature statistics and root refiner, trains the text encoder + transformer: what the
#       current default's MODEL.md records)
# WORK_DIR gets the data, checkpoints and logs. Every stage stops cleanly at its time budget with a
# checkpoint; re-running the script resumes each stage where it stopped (the transformer stage is
# meant to run in chunks: TRANSFORMER_MINUTES per call, default 75). The finished parts are then
# copied into assets/models/default.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(realpath -m "${1:?usage: $0 WORK_DIR [--transformer-only]}")
only=${2:-}
momask=${MOMASK:-"$root/build/app/momask"}
source "$root/scripts/dataset-for-training.sh"
source "$root/scripts/seed-from-default.sh"

model="$work/default"
stage() {   # stage NAME STEPS MINUTES CONFIG
    local resume=()
    [ -d "$model/training/$1/latest" ] && resume=(--resume)
    "$momask" train "$1" --data "$work/ds" --model "$model" --steps "$2" --minutes "$3" --config "$4" "${resume[@]}" \
        2>&1 | tee -a "$work/$1.log"
}
if [ "$only" = "--transformer-only" ]; then
    seed_from_default "$model" tokenizer.safetensors
else
    stage tokenizer 900 40 '{"training": {"warmup_steps": 100, "validate_every": 300, "log_every": 25}}'
fi
# Crops of random length with captions drafted for each crop, content-balanced draws, a caption
# vocabulary trained on those captions, batches of similar-length crops (engine/train/TokenCrops.h).
stage transformer 3600 "${TRANSFORMER_MINUTES:-75}" '{"training": {"learning_rate": 3e-4, "warmup_steps": 200, "validate_every": 250, "log_every": 25},
    "text_tokenizer": {"vocab_size": 2000},
    "crops": {"crops_per_clip": 4, "min_frames": 48, "expressive_captions": 2, "core_captions": 2, "balance_power": 0.5, "detail_share": 0.3, "length_buckets": 4}}'
[ "$only" = "--transformer-only" ] ||
    stage refiner 1500 6 '{"training": {"warmup_steps": 100, "validate_every": 500, "log_every": 50}}'

out="$root/assets/models/default"
mkdir -p "$out"
for f in config.json stats.safetensors tokenizer.model caption_words.txt tokenizer.safetensors transformer.safetensors \
         text_encoder.safetensors text_encoder.json refiner.safetensors; do
    [ -f "$model/$f" ] && cp "$model/$f" "$out/$f"
done
ls -l "$out"
