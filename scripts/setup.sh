#!/usr/bin/env bash
# Installs missing Debian packages and lays out the catkin workspace in .ws/
# with src/hairl linking back to this repository.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/scripts/setup_deps.sh"
mkdir -p "$repo/.ws/src"
[ -L "$repo/.ws/src/hairl" ] || ln -sfn ../.. "$repo/.ws/src/hairl"
