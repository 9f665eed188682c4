#!/usr/bin/env bash
# Installs missing Debian packages and lays out the catkin workspace in .ws/.
# .ws/src/hairl is a folder of links to the repository's top-level entries,
# not one link to the repository itself: the repository holds .ws, and a link
# to it would put the workspace inside its own package (rosrun and roslaunch,
# which search package folders with find -L, would then see every executable
# twice).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/scripts/setup_deps.sh"
pkg="$repo/.ws/src/hairl"
[ -L "$pkg" ] && rm "$pkg"
mkdir -p "$pkg"
for link in "$pkg"/*; do
  [ -L "$link" ] && [ ! -e "$link" ] && rm "$link"   # entries since removed
done
for entry in "$repo"/*; do
  ln -sfn "$entry" "$pkg/$(basename "$entry")"
done
