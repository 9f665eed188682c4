#!/usr/bin/env bash
# Runs every test: the core's gtests and the nodes' rostests. Fails when any
# test fails (catkin_make run_tests alone always exits 0).
set -euo pipefail
source "$(dirname "$0")/env.sh"
cd "$ws"
rm -rf build/test_results
catkin_make -j2 tests > "$ws/build.log" 2>&1 || {
  tail -n 60 "$ws/build.log"; echo "test build failed" >&2; exit 1; }
# -j1: the rostests each start a master and nodes; two cores are not enough
# to run them side by side without timing out.
catkin_make run_tests -j1 2>&1 | tee "$ws/test.log" | grep -E '^\[ +(OK|FAILED|SKIPPED) +\]|^\[ RUN|Skipp|FAILURE|ERROR|^Summary' || true
status=0
catkin_test_results build/test_results > "$ws/test_results.txt" 2>&1 || status=$?
cat "$ws/test_results.txt" | tail -n 20
/usr/bin/python3 "$repo/scripts/test_summary.py" build/test_results
exit $status
