#!/usr/bin/env bash
# Data-parallel training on this machine: N ranks of `momask train ...` or `momask finetune ...` on
# 127.0.0.1, started with torchrun's environment (RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR,
# MASTER_PORT; see engine/train/DataParallel.h).
#
#   scripts/train-distributed.sh N tokenizer|transformer|refiner|evaluator --data DIR --model DIR [--threads T] [--batch B] ...
#   scripts/train-distributed.sh N finetune --base DIR --data DIR --out DIR [--threads T] [--batch B] ...
#
# --threads is per rank, --batch per rank (global batch = B x N). Rank 0 prints and writes; the
# others' output goes to MODEL/training/rank-R.log (finetune: OUT.rank-R.log beside OUT, which
# appears only when the fine-tune is done). Ctrl-C (or SIGTERM) is passed to every rank:
# the first stops them all cleanly after the same step with a checkpoint, a second kills them.
# Exits 0 when every rank succeeded, else the first failing rank's status (a rank killed by a
# signal: 128 + the signal). MOMASK (the momask executable, default build/app/momask),
# MASTER_PORT (default: a free one) and MOMASK_DIST_TIMEOUT_SECONDS are read from the environment.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

if [[ $# -lt 2 || ! $1 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 N STAGE --data DIR --model DIR [momask train options...]  (N: number of ranks)" >&2
  echo "       $0 N finetune --base DIR --data DIR --out DIR [momask finetune options...]" >&2
  exit 2
fi
ranks=$1
shift
momask=${MOMASK:-$root/build/app/momask}
[[ -x $momask ]] || { echo "$momask: not built (bash scripts/build.sh, or set MOMASK)" >&2; exit 2; }

command=(train "$1")
folder=--model
[[ $1 == finetune ]] && command=(finetune) && folder=--out
shift
model=""
args=("$@")
for ((i = 0; i < ${#args[@]}; ++i)); do
  [[ ${args[i]} == "$folder" ]] && model=${args[i + 1]:-}
  [[ ${args[i]} == "$folder"=* ]] && model=${args[i]#"$folder"=}
done
[[ -n $model ]] || { echo "$0: $folder DIR is required" >&2; exit 2; }
logs=$model/training/rank-
if [[ $folder == --out ]]; then
  logs=${model%/}.rank-
  mkdir -p "$(dirname "$model")"
else
  mkdir -p "$model/training"
fi

port=${MASTER_PORT:-$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')}

# Each rank in its own process group (job control), so that a Ctrl-C in the terminal reaches this
# script alone and is passed on once, not twice.
set -m
pids=()
for ((r = 0; r < ranks; ++r)); do
  log=/dev/stderr
  ((r > 0)) && log=$logs$r.log
  RANK=$r WORLD_SIZE=$ranks LOCAL_RANK=$r MASTER_ADDR=127.0.0.1 MASTER_PORT=$port \
    "$momask" "${command[@]}" "$@" >>"$log" 2>&1 &
  pids+=($!)
done

signals=0
forward() {
  signals=$((signals + 1))
  local signal=INT
  ((signals > 1)) && signal=KILL
  echo "train-distributed: passing SIG$signal to ${#pids[@]} ranks" >&2
  kill -s "$signal" "${pids[@]}" 2>/dev/null
}
trap forward INT TERM

status=0
for ((r = 0; r < ranks; ++r)); do
  # wait returns early (> 128) when a trapped signal arrives: wait again until the rank has ended.
  while true; do
    wait "${pids[r]}"
    code=$?
    kill -0 "${pids[r]}" 2>/dev/null || break
  done
  if ((code != 0)); then
    echo "train-distributed: rank $r failed (exit status $code)$( ((r > 0)) && echo "; its output: $logs$r.log")" >&2
    ((status == 0)) && status=$code
  fi
done
exit $status
