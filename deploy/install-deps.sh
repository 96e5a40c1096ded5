#!/usr/bin/env bash
# Installs every Debian 12 package gbc needs to build, run and test.
# Idempotent and non-interactive: safe to run again; works as root (no sudo needed)
# or as a user with sudo.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config git
  # middleware: Fast DDS 2.9.1, Fast CDR 1.0.26, the IDL generator and the CLI tools
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # algorithms
  libeigen3-dev libassimp-dev libyaml-cpp-dev nlohmann-json3-dev
  # convex hulls (reentrant libqhull_r): classic force-closure test and Ferrari-Canny quality
  libqhull-dev
  # gbc record / replay: SQLite recordings (the sqlite3 shell reads them)
  libsqlite3-dev sqlite3
  # learning, images: cv::ml::ANN_MLP for the handle classifier; imgproc/imgcodecs for PNG
  # renders (not libopencv-dev, which pulls VTK)
  libopencv-ml-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  # tests and benchmarks; assimp's hostile sample files for the intake tests
  googletest libgtest-dev libgmock-dev libbenchmark-dev assimp-testmodels
  # peers for benchmarks only (never on the product's path): CGAL's SDF segmentation,
  # GLPK's exact LP force-closure reference
  libcgal-dev libglpk-dev
  # another vendor's DDS for the interop test (tests/interop): Eclipse Cyclone DDS C API and its idlc
  cyclonedds-dev cyclonedds-tools
  # DDS Security (--secure): openssl makes the identities (deploy/security/make-identities.sh);
  # libssl and tinyxml2 check the files before Fast DDS reads them (services/dds/participant_security.cpp)
  openssl libssl-dev libtinyxml2-dev
  # fuzzing (tests/fuzz): clang++-14, libFuzzer and the sanitizer runtimes, llvm-symbolizer for stacks
  clang-14 libclang-rt-14-dev llvm-14
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
