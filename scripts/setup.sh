#!/usr/bin/env bash
# Installs every Debian 12 package MoMask Studio needs. Safe to re-run: only missing packages are
# installed, and nothing is fetched when all are present. Needs root (or sudo) when something is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libtorch-dev libopenblas0-openmp          # OpenBLAS is mandatory: the reference BLAS is 33x slower
  libgloo-dev                               # the Gloo headers of libtorch's c10d data-parallel training (engine/train/DataParallel)
  libsentencepiece-dev
  wordnet-dev wordnet-base                  # WordNet 3.0: prompts reworded into the words the model learnt
  libglfw3-dev libimgui-dev libglm-dev libtinygltf-dev libstb-dev nlohmann-json3-dev libcli11-dev
  libdbus-1-dev dbus-daemon                 # the desktop portal's file chooser (ui/PortalFileChooser); its tests run a private bus
  libgtest-dev
  clang-14 libclang-rt-14-dev               # libFuzzer + ASan/UBSan for the readers' fuzz harnesses (scripts/fuzz.sh)
  xvfb xauth libgl1-mesa-dri mesa-utils      # headless rendering for the app's tests
  libegl-dev libegl-mesa0                    # ... and a GL context without a display (tests/app/HeadlessGl)
  fonts-dejavu-core                          # the app's UI font
)
# Khronos' glTF validator runs on node: Debian's nodejs + npm, unless a node with npm is already
# installed (e.g. NodeSource's nodejs, which bundles npm and conflicts with Debian's npm package).
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages present"
fi

# libtorch calls whatever libblas.so.3 points to: make sure it is OpenBLAS, not the reference BLAS.
blas=$(readlink -f "$(ldconfig -p | awk '/libblas.so.3 .*x86-64/ {print $NF; exit}')" 2>/dev/null || true)
case "$blas" in
  *openblas*) ;;
  *) echo "setup: warning: libblas.so.3 resolves to '$blas', not OpenBLAS; model code will be slow" >&2 ;;
esac

# Khronos' glTF validator (npm; the tests validate every .glb we write with it). Pinned; installed
# into build/tools. Without network the glTF validation tests skip with a message.
validator_version=2.0.0-dev.3.10
if [ ! -f "$root/build/tools/node_modules/gltf-validator/package.json" ]; then
  echo "setup: installing gltf-validator $validator_version into build/tools"
  mkdir -p "$root/build/tools"
  npm install --silent --no-audit --no-fund --prefix "$root/build/tools" "gltf-validator@$validator_version" >/dev/null 2>&1 ||
    echo "setup: warning: could not install gltf-validator from npm; glTF validation tests will skip" >&2
fi
