#!/usr/bin/env bash
# The held-out-content fine-tune of docs/FINETUNE.md: a motion content the base model has never
# seen, then taught to it by `momask finetune`.
#   1. WORK/heldout-base: a base model trained by the default model's recipe (its transformer
#      stage, 1,200 steps in at most 40 minutes) on the Bandai Namco data without the takes of the
#      held-out contents (HOLD_OUT, default "bow walk-back guide": 45 takes); it reuses the default
#      model's motion tokenizer, feature statistics, caption vocabulary and root refiner, which
#      never map text to motion;
#   2. WORK/heldout-takes: those takes imported as a user's local data (`momask dataset import`,
#      plain layout, content and style labels only, so the dataset builder drafts their captions);
#   3. WORK/heldout-finetune: the fine-tune, with the remaining Bandai data replayed, measured before
#      and after on the held-out takes, on the base data's test split and with the shipped
#      evaluator's scores of generated motions.
#   [HOLD_OUT="bow guide"] scripts/finetune-heldout.sh WORK_DIR    (about an hour on 2 CPU cores;
#   re-running skips the data and base parts that are done, and resumes a base run that was killed)
# Another HOLD_OUT needs a fresh WORK_DIR (or WORK/ds-heldout and WORK/heldout-base removed).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(realpath -m "${1:?usage: $0 WORK_DIR}")
momask=${MOMASK:-"$root/build/app/momask"}
source "$root/scripts/seed-from-default.sh"
hold_out=${HOLD_OUT:-"bow walk-back guide"}
pattern="_($(echo "$hold_out" | tr ' ' '|'))_"
mkdir -p "$work"
[ -d "$work/mocap/bandai-namco" ] || bash "$root/../shared/data/extract.sh" "$work/mocap"
bandai="$work/mocap/bandai-namco"

# The Bandai tree without the held-out takes (links), and copies of the held-out takes in the plain
# layout, as a user's takes with content and style labels.
built=false
[ -f "$work/ds-heldout/dataset.bin" ] && built=true
rm -rf "$work/heldout-src"
$built || rm -rf "$work/heldout-root"
for set in "$bandai"/dataset-*; do
    name=$(basename "$set")
    mkdir -p "$work/heldout-src/$name"
    $built || { mkdir -p "$work/heldout-root/$name/data"; ln -s "$set/cfg" "$work/heldout-root/$name/cfg"; }
    for f in "$set"/data/*; do
        file=$(basename "$f")
        if [[ ! "$file" =~ $pattern ]]; then
            $built || ln -s "$f" "$work/heldout-root/$name/data/$file"
        elif [[ "$file" == *.bvh ]]; then
            IFS=_ read -r _ content style _ <<< "${file%.bvh}"
            cp "$f" "$work/heldout-src/$name/$file"
            printf '{"content": "%s", "style": "%s"}\n' "$content" "$style" > "$work/heldout-src/$name/${file%.bvh}.json"
        fi
    done
done
$built || "$momask" dataset build --root "$work/heldout-root" --out "$work/ds-heldout"

base="$work/heldout-base"
seed_from_default "$base" tokenizer.safetensors
if [ ! -f "$base/transformer.safetensors" ]; then   # a stopped run resumes
    resume=()
    [ -d "$base/training/transformer/latest" ] && resume=(--resume)
    "$momask" train transformer --data "$work/ds-heldout" --model "$base" --steps 1200 --minutes 40 "${resume[@]}" \
        --config '{"training": {"learning_rate": 3e-4, "warmup_steps": 100, "validate_every": 300, "log_every": 25}}' \
        2>&1 | tee -a "$work/heldout-base.log"
fi

rm -rf "$work/heldout-takes" "$work/heldout-finetune"
"$momask" dataset import "$work/heldout-src" --out "$work/heldout-takes"
start=$SECONDS
"$momask" finetune --base "$base" --data "$work/heldout-takes" --out "$work/heldout-finetune" \
    --replay "$work/ds-heldout" --evaluator "$root/assets/models/evaluator" --steps "${STEPS:-200}" --lr "${LR:-5e-5}" \
    2>&1 | tee "$work/heldout-finetune.log"
echo "finetune command: $((SECONDS - start)) s in all" | tee -a "$work/heldout-finetune.log"
