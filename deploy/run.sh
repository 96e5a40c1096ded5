#!/usr/bin/env bash
# The main job: installs the packages, builds gbc, and runs the most complete job there is so
# far: generate the bundled synthetic mug, print its intake report, and grasp it with the whole
# pipeline in one process (segment -> fit -> classify -> plan, certificate verified).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${GBC_BUILD_DIR:-$root/build}
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
gbc="$build_dir/services/cli/gbc"
mkdir -p "$build_dir/objects" "$build_dir/models"
"$gbc" generate mug --out "$build_dir/objects/mug.ply"
"$gbc" inspect "$build_dir/objects/mug.ply"

# The handle classifier's model: the committed one when there is one, else one trained here
# (seconds) on the generator's ground-truth part parameters, reproducibly from seed 1.
model="$root/common/classify/model/handle_model.yml"
if [ ! -f "$model" ]; then
  model="$build_dir/models/handle_model_ground_truth.yml"
  [ -f "$model" ] || "$gbc" train --ground-truth --seed 1 --out "$model"
fi
"$gbc" plan "$build_dir/objects/mug.ply" --model "$model" --json "$build_dir/objects/mug_grasp.json"
