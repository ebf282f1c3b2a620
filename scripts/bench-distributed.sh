#!/usr/bin/env bash
# Data-parallel speed on this machine (docs/BENCHMARKS.md): STEPS steps of STAGE (refiner or
# tokenizer; default refiner) in its default configuration at a global batch of 32, once as
# 1 rank x 2 threads (batch 32) and once as 2 ranks x 1 thread (batch 16 each,
# scripts/train-distributed.sh), on DATASET. (The transformer stage drafts its crops' captions
# first, 2.5-8 min per rank, rank after rank: too slow to repeat at a quiet moment.)
# Prints steps/s over the steps after the first log interval (warm-up excluded), the ratio, the
# gradient all-reduce's time per step, and the load average before and after each run.
#
#   scripts/bench-distributed.sh DATASET WORK [STAGE] [STEPS]     (STEPS: default 200, a multiple of 10)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[[ $# -ge 2 && -d $1 ]] || { echo "usage: $0 DATASET WORK [STEPS]" >&2; exit 2; }
data=$1
work=$2
stage=${3:-refiner}
steps=${4:-200}
momask=${MOMASK:-$root/build/app/momask}
config='{"training": {"log_every": 10, "validate_every": 100000, "validation_batches": 1}}'

fresh_model() {
  rm -rf "$1"
  mkdir -p "$1"
  cp "$root"/assets/models/default/{stats.safetensors,tokenizer.model,caption_words.txt} "$1/"   # no caption tokenizer training
}

# "steps/s allreduce_ms" over the log records after the first (steps 11..STEPS).
rate() {
  python3 - "$1" <<'EOF'
import json, sys
records = [json.loads(line) for line in open(sys.argv[1]) if '"loss"' in line][1:]
steps = 10 * len(records)
seconds = sum(10 / r["steps_per_second"] for r in records)
allreduce = [r["allreduce_ms"] for r in records if "allreduce_ms" in r]
print(f"{steps / seconds:.3f} {sum(allreduce) / len(allreduce) if allreduce else 0:.1f}")
EOF
}

fresh_model "$work/one"
echo "1 rank x 2 threads: load before $(cut -d' ' -f1-3 /proc/loadavg)"
"$momask" train "$stage" --data "$data" --model "$work/one" --steps "$steps" --batch 32 --threads 2 --config "$config" \
  >"$work/one.log" 2>&1
echo "  load after $(cut -d' ' -f1-3 /proc/loadavg)"
read -r one _ < <(rate "$work/one/training/$stage/log.jsonl")

fresh_model "$work/two"
echo "2 ranks x 1 thread: load before $(cut -d' ' -f1-3 /proc/loadavg)"
MOMASK=$momask bash "$root/scripts/train-distributed.sh" 2 "$stage" --data "$data" --model "$work/two" --steps "$steps" \
  --batch 16 --threads 1 --config "$config" >"$work/two.log" 2>&1
echo "  load after $(cut -d' ' -f1-3 /proc/loadavg)"
read -r two allreduce < <(rate "$work/two/training/$stage/log.jsonl")

echo "steps/s  1 rank x 2 threads: $one   2 ranks x 1 thread: $two   ratio $(python3 -c "print(round($two / $one, 2))")"
echo "gradient all-reduce: $allreduce ms per step ($(python3 -c "print(round(100 * $allreduce / 1000 * $two, 1))") % of a 2-rank step)"
