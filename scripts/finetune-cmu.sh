#!/usr/bin/env bash
# The fine-tune of docs/FINETUNE.md: the three CMU takes of ../shared/data/cmu (subject 131,
# "Michael Jackson styled motions", 120 fps, 31 joints), which the default model has never seen,
# imported onto our skeleton with captions drafted from their motion, fine-tuned from the default
# model with the Bandai Namco data replayed, and measured before and after (held-out take, the
# parent's test split, generated motions scored by the shipped evaluator).
#   scripts/finetune-cmu.sh WORK_DIR      (about 15 minutes on 2 CPU cores)
# Writes WORK/cmu-takes (the imported takes), WORK/cmu-finetune (the new model, its MODEL.md) and
# WORK/cmu-finetune.log.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(realpath -m "${1:?usage: $0 WORK_DIR}")
momask=${MOMASK:-"$root/build/app/momask"}
source "$root/scripts/dataset-for-training.sh"   # WORK/ds: the base data, replayed

rm -rf "$work/cmu-takes" "$work/cmu-finetune"
"$momask" dataset import "$root/../shared/data/cmu" --out "$work/cmu-takes" --content walk
start=$SECONDS
"$momask" finetune --base "$root/assets/models/default" --data "$work/cmu-takes" --out "$work/cmu-finetune" \
    --replay "$work/ds" --evaluator "$root/assets/models/evaluator" --steps "${STEPS:-200}" --lr "${LR:-5e-5}" \
    2>&1 | tee "$work/cmu-finetune.log"
echo "finetune command: $((SECONDS - start)) s in all" | tee -a "$work/cmu-finetune.log"
