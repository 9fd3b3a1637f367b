#!/usr/bin/env bash
# Installs, with apt-get, whatever libsph needs that this Debian 12 machine lacks. Idempotent:
# a machine that has everything runs no apt-get at all.
set -euo pipefail
packages=(g++ cmake make git pkg-config libeigen3-dev libhdf5-dev libcli11-dev catch2 libfmt-dev
          libtomlplusplus-dev nlohmann-json3-dev clang-format python3 python3-numpy python3-matplotlib python3-h5py
          slurm-wlm munge   # the scour_sweep job-array test (a private cluster)
          paraview python3-paraview)  # pvpython: the XDMF reader test, scripts/render_velocity.py
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
