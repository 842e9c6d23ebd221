#!/usr/bin/env bash
# Installs every Debian 12 package modemorph builds, tests and benchmarks with. Run as root (or with sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  cmake g++ make pkg-config git ca-certificates \
  libeigen3-dev libcli11-dev libtomlplusplus-dev \
  libglfw3-dev libimgui-dev libglm-dev libosmesa6-dev libstb-dev libgl-dev libegl-dev python3-glad \
  libgtest-dev libgmock-dev libbenchmark-dev \
  clang libclang-rt-14-dev lld \
  xvfb xauth imagemagick x11-apps
