#!/usr/bin/env bash
# The test command: installs the packages, builds everything and runs the whole ctest suite.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${GBC_BUILD_DIR:-$root/build}
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
cd "$build_dir"
ctest --output-on-failure -j "${GBC_JOBS:-$(nproc)}" --timeout 600
