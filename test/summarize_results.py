#!/usr/bin/env python3
"""Prints each failed test case with the start of its failure message, then
'N passed, N failed' over every gtest and rostest case.

Exits with catkin_test_results' verdict (non-zero when anything failed, errored or is missing).
"""
import glob
import subprocess
import sys
import xml.etree.ElementTree as ET


def print_message(case, max_lines=12):
    """The failure text gtest wrote, so a log that keeps only its tail still says what broke."""
    for kind in ("failure", "error"):
        for node in case.findall(kind):
            text = (node.get("message") or node.text or "").strip()
            lines = text.splitlines()
            for line in lines[:max_lines]:
                print("    " + line)
            if len(lines) > max_lines:
                print(f"    ... ({len(lines) - max_lines} more lines)")


def main(results_dir):
    passed = failed = 0
    files = glob.glob(results_dir + "/**/*.xml", recursive=True)
    for path in files:
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            print("unreadable result file:", path)
            failed += 1
            continue
        for case in root.iter("testcase"):
            bad = case.find("failure") is not None or case.find("error") is not None
            if case.find("skipped") is not None:
                continue
            if bad:
                failed += 1
                print("FAILED:", case.get("classname", ""), case.get("name", ""), "(" + path + ")")
                print_message(case)
            else:
                passed += 1
    verdict = subprocess.call(["catkin_test_results", results_dir], stdout=subprocess.DEVNULL)
    if not files:
        print("no test results found in", results_dir)
        verdict = 1
    if verdict != 0 and failed == 0:
        failed = 1  # a test binary that crashed leaves no case behind; count it
    print(f"{passed} passed, {failed} failed")
    return 1 if (verdict != 0 or failed) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
