#!/usr/bin/env python3
"""Fails when a doctest test name holds a ';'.

doctest_discover_tests hands ctest the names as a CMake list, so a ';' cuts a name in two and
ctest then runs neither half's case (and reports the run as passed). Usage:
check-test-names.py DIR...  (every *.cpp under each DIR is read).
"""
import pathlib
import re
import sys

# TEST_CASE / TEST_CASE_FIXTURE / TEST_CASE_TEMPLATE... with the name as one or more adjacent
# string literals (C++ joins them), possibly over several lines.
NAME = re.compile(r'\bTEST_CASE\w*\s*\(\s*(?:\w+\s*,\s*)?((?:"(?:[^"\\]|\\.)*"\s*)+)')


def main(dirs):
    bad = []
    for folder in dirs:
        for path in sorted(pathlib.Path(folder).rglob("*.cpp")):
            text = path.read_text(encoding="utf-8", errors="replace")
            for match in NAME.finditer(text):
                if ";" in match.group(1):
                    line = text.count("\n", 0, match.start()) + 1
                    bad.append(f"{path}:{line}: test name holds ';': {match.group(1).strip()}")
    for message in bad:
        print(message, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or ["tests"]))
