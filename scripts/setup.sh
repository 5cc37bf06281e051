#!/usr/bin/env bash
# Installs the Debian 12 packages roomslam builds and runs with. Safe to run again: it only calls
# apt-get when a package is missing.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libceres-dev libpcl-dev libvtk9-dev libboost-dev
  libopencv-dev libopencv-dnn-dev
  libglew-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev libgoogle-perftools-dev
  libbz2-dev liblz4-dev libx11-dev
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libtf2-msgs-dev
  xvfb xauth python3
  dpkg-dev file
  clang-14 libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
