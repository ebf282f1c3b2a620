#!/usr/bin/env bash
# Trains the two ablation models of the benchmark table (docs/RESULTS.md) beside the default model:
#   WORK/incontext   MoMask++ with in-context fusion ([text; motion] through one encoder) on the
#                    default model's motion tokenizer
#   WORK/fullscale   a MoMask-style full-scale residual quantiser (scales {1, 1, 1}: every layer at
#                    full resolution, paper Table 4 D); with FULLSCALE_TRANSFORMER=1 also its own
#                    masked transformer (240 token slots instead of 140: about 25 more minutes)
# Both use the default model's feature statistics and caption tokenizer, so that only the part
# under study differs. About 35 minutes on 2 CPU cores; re-running resumes a stopped stage.
#   [FULLSCALE_TRANSFORMER=1] scripts/train-ablations.sh WORK_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(realpath -m "${1:?usage: $0 WORK_DIR}")
momask=${MOMASK:-"$root/build/app/momask"}
source "$root/scripts/dataset-for-training.sh"
source "$root/scripts/seed-from-default.sh"

stage() {   # stage MODEL_DIR NAME STEPS CONFIG
    local resume=()
    [ -d "$1/training/$2/latest" ] && resume=(--resume)
    "$momask" train "$2" --data "$work/ds" --model "$1" --steps "$3" --minutes 60 --config "$4" "${resume[@]}" \
        2>&1 | tee -a "$1/$2.log"
}

seed_from_default "$work/incontext" tokenizer.safetensors
stage "$work/incontext" transformer 500 \
    '{"training": {"learning_rate": 3e-4, "warmup_steps": 100, "validate_every": 250, "log_every": 25}, "transformer": {"fuse_mode": "in_context"}}'

seed_from_default "$work/fullscale"
stage "$work/fullscale" tokenizer 300 \
    '{"training": {"warmup_steps": 100, "validate_every": 150, "log_every": 25}, "tokenizer": {"scales": [1, 1, 1]}}'
[ "${FULLSCALE_TRANSFORMER:-0}" = 1 ] && stage "$work/fullscale" transformer 300 \
    '{"training": {"learning_rate": 3e-4, "warmup_steps": 100, "validate_every": 150, "log_every": 25}}'
exit 0
