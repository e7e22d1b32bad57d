#!/usr/bin/env python3
"""Counts the test cases in the JUnit XML files below a results folder and prints
"N passed, N failed" (preceded by "N skipped" when some were skipped). Exits 1 when a
case failed or none ran, 2 when a results file cannot be parsed.
Usage: scripts/count_test_results.py build_ws/build/test_results"""
import pathlib
import sys
import xml.etree.ElementTree as ET


def main(results_dir):
    passed = failed = skipped = 0
    for path in sorted(pathlib.Path(results_dir).rglob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as error:
            print(f"cannot parse test results {path}: {error}", file=sys.stderr)
            return 2
        for case in root.iter("testcase"):
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
            elif case.find("skipped") is not None or case.get("result") == "skipped":
                skipped += 1
            else:
                passed += 1
    if skipped:
        print(f"{skipped} skipped")
    print(f"{passed} passed, {failed} failed")
    if passed + failed + skipped == 0:
        print(f"no test results in {results_dir}: no tests ran", file=sys.stderr)
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
