#!/usr/bin/env bash
# Installs the Debian 12 packages hstsim builds and tests with (the python3-* ones: the Python
# package python/hstsim and its tests, run with /usr/bin/python3). apt-get runs only when
# something is missing, so a machine that already has everything is not touched.
set -euo pipefail
PKGS=(cmake ninja-build g++ make pkg-config
      libsundials-dev libsuitesparse-dev libhdf5-dev libyaml-cpp-dev
      libeigen3-dev libspectra-dev libgtest-dev libgmock-dev libcli11-dev
      nlohmann-json3-dev hdf5-tools python3
      python3-h5py python3-numpy python3-pandas python3-matplotlib python3-yaml python3-pytest python3-meshio)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
