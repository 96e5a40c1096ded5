#!/usr/bin/env bash
# Configures and builds gbc (Release, warnings as errors) into ${GBC_BUILD_DIR:-build}.
# Installs nothing; deploy/run.sh and deploy/test.sh call deploy/install-deps.sh first.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${GBC_BUILD_DIR:-$root/build}
jobs=${GBC_JOBS:-$(nproc)}
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DGBC_WERROR=ON "$@"
cmake --build "$build_dir" -j "$jobs"
