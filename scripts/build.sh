#!/usr/bin/env bash
# Configures and builds MoMask Studio into ./build (Release-with-debug-info, Ninja, 2 jobs).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${MOMASK_JOBS:-2}
# ccache: share hits between clones of this repository (CI builds a fresh clone every time).
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
cmake --build "$root/build" -j "$jobs"
