#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (skipped when all are present) and builds the
# project into build/ (Release, tests on). Safe to run again: it only redoes what changed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${AOC_BUILD_DIR:-$root/build}" # another folder for development builds

packages=(paraview paraview-dev python3-paraview libeigen3-dev mpi-default-dev libdouble-conversion-dev
  xvfb xauth zlib1g-dev ninja-build cmake g++ python3-numpy python3-matplotlib clang
  libclang-rt-14-dev libzstd-dev qttools5-dev qtxmlpatterns5-dev-tools dpkg-dev libarchive-dev
  pybind11-dev python3-venv python3-pip python3-scipy)
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=()
  if ((EUID != 0)); then
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update
  "${sudo[@]}" apt-get install -y "${missing[@]}"
fi

# PyPI packages for /usr/bin/python3 that Debian does not package: scikit-fem and pyamg, the
# solver of Scripts/generate-simulation.py. Without their dependencies, which Debian's numpy and
# scipy provide (pip would otherwise put newer ones in front of them for every script); pyamg
# 5.0 is the last release that runs on Debian 12's SciPy 1.10.
pip_packages=(scikit-fem pyamg==5.0.1)
pip_missing=()
for package in "${pip_packages[@]}"; do
  if ! /usr/bin/python3 -m pip show --quiet "${package%%==*}" >/dev/null 2>&1; then
    pip_missing+=("$package")
  fi
done
if ((${#pip_missing[@]})); then
  echo "setup: installing ${pip_missing[*]} from PyPI"
  pip_sudo=()
  if ((EUID != 0)); then
    pip_sudo=(sudo)
  fi
  "${pip_sudo[@]}" /usr/bin/python3 -m pip install --break-system-packages --no-deps "${pip_missing[@]}"
fi

# /usr/bin/python3 is the interpreter that has Debian's vtkmodules and paraview packages.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON \
  -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build "$build" -j "${AOC_BUILD_JOBS:-$(nproc)}"
