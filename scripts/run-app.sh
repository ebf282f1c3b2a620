#!/usr/bin/env bash
# Sets up, builds and starts MoMask Studio with the default model.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
exec "$root/build/app/momask-studio" "$@"
