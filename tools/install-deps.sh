#!/usr/bin/env bash
# Installs the Debian packages mapray builds and runs with, only those that are missing.
# Idempotent: when everything is present it changes nothing and touches no network.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libembree-dev            # ray traversal (Embree 3)
  libopenimageio-dev       # image files other than PNG and plain EXR (the image-file module)
  libpng-dev               # PNG textures and output, in-process (renderer/core/png_codec.h)
  libopenexr-dev           # EXR images and part files, in-process (renderer/core/exr_codec.h)
  libosd-dev               # OpenSubdiv (displacement issues)
  libopenvdb-dev libboost-iostreams-dev   # solid textures in VDB grids
  libglm-dev libtbb-dev
  libtinygltf-dev          # glTF 2.0 meshes
  libtomlplusplus-dev      # scene files
  libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib       # sweep charts (tools/plot_sweep.py)
  slurm-wlm munge          # the cluster test's local Slurm (tools/slurm-local.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
