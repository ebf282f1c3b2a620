#!/usr/bin/env bash
# `cmake --install` gives a working CLI and app: installs BUILD into a fresh prefix outside the
# build folder (so nothing can fall back to the source tree; engine/util/AssetPaths.h), checks the
# files, generates a clip with the installed default model from another folder, and renders one
# frame of the installed app under Xvfb.
#   install-test.sh CMAKE BUILD_DIR
set -euo pipefail
cmake=$1 build=$2
prefix=$(mktemp -d /tmp/momask-install-test.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
fail() { echo "install test: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" >/dev/null
for f in bin/momask bin/momask-studio lib/momask_spm.so share/momask/models/default/config.json \
         share/momask/characters/default.glb share/applications/momask-studio.desktop \
         share/icons/hicolor/scalable/apps/momask-studio.svg; do
    [ -e "$prefix/$f" ] || fail "$f is not installed"
done
grep -q '^Exec=momask-studio$' "$prefix/share/applications/momask-studio.desktop" || fail "the desktop entry does not start momask-studio"

cd "$prefix"   # not the source tree, not the build folder
env -u MOMASK_SPM_MODULE "$prefix/bin/momask" generate "a person walks forward" --seconds 2 --seed 3 --out "$prefix/walk.bvh" >"$prefix/generate.log" 2>&1 ||
    fail "the installed momask could not generate: $(tail -3 "$prefix/generate.log")"
grep -q '^MOTION' "$prefix/walk.bvh" || fail "the generated walk.bvh is not a BVH"

xvfb-run -a -s '-screen 0 1280x720x24' env -u MOMASK_SPM_MODULE "$prefix/bin/momask-studio" --size 960x540 \
    --screenshot "$prefix/shot.png" >"$prefix/studio.log" 2>&1 || fail "the installed app did not start: $(tail -3 "$prefix/studio.log")"
[ -s "$prefix/shot.png" ] || fail "the installed app wrote no screenshot"
echo "install test: $prefix has a working momask and momask-studio"
