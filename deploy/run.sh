#!/usr/bin/env bash
# The main job: installs the packages, builds gbc, and runs the most complete job there is
# so far: generate the bundled synthetic mug and print its intake report.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${GBC_BUILD_DIR:-$root/build}
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
gbc="$build_dir/services/cli/gbc"
mkdir -p "$build_dir/objects"
"$gbc" generate mug --out "$build_dir/objects/mug.ply"
"$gbc" inspect "$build_dir/objects/mug.ply"
