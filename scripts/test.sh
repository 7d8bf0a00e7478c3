#!/usr/bin/env bash
# Runs the whole test suite: (re)configures and builds incrementally, then every ctest test
# (labels: unit, cli). Needs the packages that scripts/setup.sh installs.
set -euo pipefail
project_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$project_dir"
cmake --preset release > /dev/null
cmake --build --preset release
ctest --preset release -j "$(nproc)"
