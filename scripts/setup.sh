#!/usr/bin/env bash
# Installs everything Lucerna needs from Debian's packages (run as root or with sudo available).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libglfw3-dev libglm-dev libstb-dev libtinyobjloader-dev libimgui-dev
  libgtest-dev libgmock-dev nlohmann-json3-dev libcli11-dev libepoxy-dev libtinygltf-dev
  libmeshoptimizer-dev libdraco-dev  # glTF EXT_meshopt_compression (gltfpack -c) and Draco decoding
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri mesa-utils
  xvfb xauth x11-utils
  clang libclang-rt-14-dev clang-format
  python3 python3-matplotlib  # scripts/plot_bench.py (lucerna bench --plot)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
