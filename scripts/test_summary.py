"""Prints one closing line 'tests: N passed, N failed, N skipped' from JUnit XML."""
import pathlib
import sys
import xml.etree.ElementTree as ET

passed = failed = skipped = 0
for path in pathlib.Path(sys.argv[1]).rglob("*.xml"):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError:
        failed += 1
        print(f"unreadable test result {path}")
        continue
    # rostest's own file wraps a test node whose cases are in a rosunit-*
    # file: it counts only when it failed (the node crashed or timed out).
    wrapper = path.name.startswith("rostest-")
    for case in root.iter("testcase"):
        if case.find("failure") is not None or case.find("error") is not None:
            failed += 1
        elif wrapper:
            continue
        elif case.find("skipped") is not None or case.get("status") == "notrun":
            skipped += 1
        else:
            passed += 1
if passed + failed == 0:
    print("no test was executed")
    sys.exit(1)
print(f"tests: {passed} passed, {failed} failed, {skipped} skipped")
sys.exit(1 if failed else 0)
