"""No unit test name may hold ';' (CTest splits a discovered name there, and each half then
matches no test case, which Catch2 reports as a pass with "No tests ran") or '[' (Catch2 reads
a tag). Exit 1 naming every such test, 0 otherwise."""
import glob
import os
import re
import sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "unit")
bad = []
for path in sorted(glob.glob(os.path.join(root, "**", "*.cpp"), recursive=True)):
    text = open(path, encoding="utf-8").read()
    for m in re.finditer(r'TEST_CASE\(\s*((?:"(?:[^"\\]|\\.)*"\s*)+)', text):
        name = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1)))
        if ";" in name or "[" in name:
            bad.append(f"{os.path.relpath(path, root)}: {name}")
for b in bad:
    print(f"test name with ';' or '[': {b}")
print(f"{len(bad)} bad test names")
sys.exit(1 if bad else 0)
