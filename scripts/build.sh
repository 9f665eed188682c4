#!/usr/bin/env bash
# Builds the workspace (Release; warnings are errors in CI).
set -euo pipefail
source "$(dirname "$0")/env.sh"
werror=OFF
[ -n "${CI:-}" ] && werror=ON
cd "$ws"
catkin_make -j2 -DCMAKE_BUILD_TYPE=Release \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_ENABLE_TESTING=ON -DHAIRL_WERROR=$werror > "$ws/build.log" 2>&1 || {
  tail -n 60 "$ws/build.log"; echo "build failed: full log in $ws/build.log" >&2; exit 1; }
echo "hairl built in $ws (log: $ws/build.log)"
