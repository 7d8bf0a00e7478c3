#!/usr/bin/env bash
# Installs every Debian package Gerotor Studio needs (the whole stack of shared/STACK.md, so later
# work adds no setup step), then configures and builds the project. Idempotent and non-interactive;
# run as root (or with sudo available) on Debian 12.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkgconf git
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libeigen3-dev libpolyclipping-dev libsundials-dev
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-svg-dev
  libocct-data-exchange-dev libtbb-dev libfontconfig-dev
  clang-14 clang libclang-rt-14-dev
  xvfb xauth libgl1-mesa-dri fonts-dejavu-core imagemagick librsvg2-bin
  pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-distributed
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done

sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} Debian package(s): ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

project_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$project_dir"
cmake --preset release
cmake --build --preset release
# The Python package gerotor (python/, docs/python.md): copied where Debian's python3 finds it,
# /usr/local/lib/python3.X/dist-packages/gerotor, so that `python3 -c "import gerotor"` works in any shell.
"${sudo_cmd[@]}" cmake --install build/release --component python > /dev/null
if (cd / && /usr/bin/python3 -c "import gerotor" 2> /dev/null); then
  echo "setup: Python package installed: $(cd / && /usr/bin/python3 -c 'import gerotor, os; print(os.path.dirname(gerotor.__file__))')"
else
  echo "setup: warning: the Python package gerotor is not importable (was pybind11 found? see docs/python.md)"
fi

# An interactive session with a display starts the desktop application; CI and headless runs (no
# display or no terminal, or GEROTOR_NO_GUI=1) get the CLI report.
if [ -n "${DISPLAY:-}" ] && [ -t 0 ] && [ -t 1 ] && [ -z "${GEROTOR_NO_GUI:-}" ] && [ -x ./build/release/gui/gerotor-studio ]; then
  echo "setup: built. A display is available: starting the desktop application gerotor-studio"
  exec ./build/release/gui/gerotor-studio
fi
echo
echo "setup: built. No display: the main job, on the embedded example design:"
echo
./build/release/cli/gerotor analyze
