#!/usr/bin/env bash
# Runs every test: the core's gtests and the nodes' rostests. Fails when any
# test fails (catkin_make run_tests alone always exits 0).
set -euo pipefail
source "$(dirname "$0")/env.sh"

# Lint first: formatting (Google style, .clang-format) and catkin_lint.
cd "$repo"
lint=0
sources=$(find src include test -name '*.cpp' -o -name '*.h')
if ! clang-format --dry-run --Werror $sources 2> "$ws/format.log"; then
  head -n 20 "$ws/format.log"; echo "lint: C++ files differ from clang-format (make format fixes them)"; lint=1
fi
catkin_lint -q -W1 --strict "$ws/src/hairl" > "$ws/lint.log" 2>&1 || { cat "$ws/lint.log"; echo "lint: catkin_lint found problems"; lint=1; }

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
/usr/bin/python3 "$repo/scripts/test_summary.py" build/test_results || status=1
[ $lint -eq 0 ] || { echo "lint failed (see above)"; status=1; }
exit $status
