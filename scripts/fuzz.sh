#!/usr/bin/env bash
# Fuzzes every reader: builds tests/fuzz with clang-14, libFuzzer, ASan and UBSan in build-fuzz/,
# gives each harness a seed corpus from files the project and its tests already have, and runs each
# for SECONDS (default 60) on 1 core. Findings (crashes, leaks, timeouts, inputs over 1.5 GB RSS)
# land in build-fuzz/findings/NAME/ and make the script exit non-zero; a summary line per harness
# (executions, coverage) is printed and kept in build-fuzz/fuzz-NAME.summary.
#   scripts/fuzz.sh [SECONDS] [NAME ...]     e.g. scripts/fuzz.sh 600, scripts/fuzz.sh 30 bvh gltf
# FUZZ_SEED=N fixes libFuzzer's random seed (CI uses 1; unset: a new seed each run). A finding's
# input belongs, once fixed, in tests/fuzz/regressions/NAME/, which ctest replays (fuzz_replay_NAME).
# Seeds from the test run's scratch folder and ../shared's data are used when present (run the
# tests first for the .momask and dataset.bin seeds).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
out="$root/build-fuzz"
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOMASK_FUZZ=ON \
    -DMOMASK_BUILD_APP=OFF -DMOMASK_BUILD_TESTS=OFF >/dev/null
cmake --build "$out" -j2

seeds() {   # seeds NAME FILE... : copies the files that exist into the corpus of NAME
    local dir="$out/corpus/$1"
    shift
    mkdir -p "$dir"
    for f in "$@"; do [ -f "$f" ] && cp -f "$f" "$dir/" || true; done
}
tmp="$root/build/test-tmp"
mkdir -p "$out/corpus/bvh"
cat >"$out/corpus/bvh/two-joints.bvh" <<'BVH'
HIERARCHY
ROOT Hips
{
  OFFSET 0 90 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 10 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 90 0 0 0 0 0 0 0
1 90 2 5 0 0 10 0 0
BVH
seeds gltf "$root/build/mocap/gltf-samples/RiggedSimple.glb" "$root/build/mocap/gltf-samples/RiggedFigure.glb"
seeds project "$tmp/ProjectFile.SaveLoadRoundTripIsExact/empty.momask" "$tmp/ProjectFile.SaveLoadRoundTripIsExact/show.momask"
seeds datasetcache $(find "$tmp" -name dataset.bin -size -200k 2>/dev/null | head -2)
seeds promptchecks "$root/assets/prompts/held-out-2026-12-17.json"
seeds safetensors "$root/assets/models/default/stats.safetensors"
# The rewrite endpoint's answers: a Content-Length 200 with a good chat reply, the same chunked, and
# a 100 Continue before a 500. printf turns each \r\n into CRLF.
mkdir -p "$out/corpus/httpanswer"
chat='{"choices": [{"message": {"role": "assistant", "content": "{\"description\": \"The person waves the right hand.\", \"seconds\": 4}"}}]}'
printf 'HTTP/1.1 200 OK\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n%s' "${#chat}" "$chat" \
    >"$out/corpus/httpanswer/length.http"
printf 'HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\n%x;ext=1\r\n%s\r\n%x\r\n%s\r\n0\r\nX-Trailer: 1\r\n\r\n' \
    20 "${chat:0:20}" $((${#chat} - 20)) "${chat:20}" >"$out/corpus/httpanswer/chunked.http"
printf 'HTTP/1.1 100 Continue\r\n\r\nHTTP/1.1 500 Internal Server Error\r\nContent-Length: 33\r\n\r\n{"error": {"message": "no model"}}' \
    >"$out/corpus/httpanswer/continue-500.http"
# The app's settings, in the shape StudioSettings::save writes.
mkdir -p "$out/corpus/settings"
cat >"$out/corpus/settings/settings.json" <<'JSON'
{
  "generate": {"guidance": 4.0, "seconds": 7.5, "seed": 1, "steps": 16, "variants": 3},
  "panels": {"bottom": 200.0, "left": 420.0, "right": 280.0},
  "rewrite": {"base_url": "http://192.168.1.5:11434/v1", "enabled": true, "model": "qwen2.5:7b", "timeout_seconds": 12.0},
  "view": {"centre_figure": false, "character": true, "contacts": false, "figure": true, "follow": true, "side_by_side": false, "trail": true}
}
JSON

# The harnesses that read a path write each input to a file in TMPDIR: in memory where there is a
# tmpfs (on disk the settings harness, which saves and fsyncs, runs ~30x slower).
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then
    export TMPDIR=/dev/shm/momask-fuzz-$$
    mkdir -p "$TMPDIR"
    trap 'rm -rf "$TMPDIR"' EXIT
fi
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(bvh gltf project datasetcache promptchecks safetensors httpanswer settings)
status=0
for name in "${names[@]}"; do
    findings="$out/findings/$name"
    mkdir -p "$findings" "$out/corpus/$name"
    log="$out/fuzz-$name.log"
    if "$out/tests/fuzz/fuzz_$name" "$out/corpus/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1536 \
        -max_len=262144 -seed="${FUZZ_SEED:-0}" -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1; then
        verdict="no finding"
    else
        verdict="FINDING (see $log, inputs in $findings)"
        status=1
    fi
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo '?')
    echo "$name: $seconds s, $runs executions, coverage $cov edges, $verdict" | tee "$out/fuzz-$name.summary"
done
exit $status
