# Sourced by the training scripts: makes sure WORK/ds holds the dataset built from the Bandai Namco
# takes (extracting them from ../shared/data first when needed). Needs $root, $work and $momask.
mkdir -p "$work"
if [ ! -f "$work/ds/dataset.bin" ]; then
    [ -d "$work/mocap/bandai-namco" ] || bash "$root/../shared/data/extract.sh" "$work/mocap"
    "$momask" dataset build --root "$work/mocap/bandai-namco" --out "$work/ds"
fi
