#!/usr/bin/env bash
# Sets up, builds and runs every test. This is what CI runs (.ci/run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j 2 --timeout 600
# Every reader's fuzz harness for 30 s (clang-14, ASan + UBSan, a fixed libFuzzer seed), seeded from
# the files the tests just wrote; a finding fails the run and leaves its input in build-fuzz/findings/.
FUZZ_SEED=1 bash "$root/scripts/fuzz.sh" 30
