# Sourced by the training scripts. `seed_from_default MODEL_DIR [FILE...]` gives MODEL_DIR (unless it
# already has a config.json) the default model's feature statistics, caption tokenizer and root
# refiner, the files named by the remaining arguments, and the config sections that go with them.
# Needs $root.
seed_from_default() {
    local dir=$1; shift
    local default="$root/assets/models/default"
    [ -f "$dir/config.json" ] && return
    mkdir -p "$dir"
    for f in stats.safetensors tokenizer.model refiner.safetensors "$@"; do cp "$default/$f" "$dir/"; done
    local keep='format skeleton fps features refiner'
    [[ " $* " == *" tokenizer.safetensors "* ]] && keep="$keep tokenizer"
    python3 -c '
import json, sys
c = json.load(open(sys.argv[1])); keep = sys.argv[3].split()
out = {k: c[k] for k in keep if k in c}
out["training"] = {k: v for k, v in c.get("training", {}).items() if k in keep}
json.dump(out, open(sys.argv[2], "w"), indent=2)' "$default/config.json" "$dir/config.json" "$keep"
}
