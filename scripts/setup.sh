#!/usr/bin/env bash
# Installs every dependency from Debian 12 packages (idempotent), then configures and builds
# quakerail in ./build (Release). Usage: bash scripts/setup.sh [--no-build]
# In CI (CI=true) warnings are errors.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libsundials-dev libeigen3-dev libsuitesparse-dev libembree-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libtbb-dev libssl-dev libassimp-dev
  libopenmpi-dev openmpi-bin
  python3-matplotlib python3-numpy python3-vtk9
  libhdf5-dev python3-h5py zlib1g-dev python3-yaml
  clang libclang-rt-14-dev
)

# Install only what is missing (apt-get update is slow; skip it when nothing is needed).
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages present"
fi

[ "${1:-}" = "--no-build" ] && exit 0

werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DQUAKERAIL_WARNINGS_AS_ERRORS=$werror
cmake --build build -j "$(nproc)"
echo "setup: built build/quakerail"
