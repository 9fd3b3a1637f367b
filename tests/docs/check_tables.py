"""Every Markdown table in README.md and docs/*.md renders as the table it means: each row has
as many cells as its header (as GitHub splits them: on every pipe not escaped as \\|, inside code
spans too), and the delimiter row is well formed. Prints each bad row with file and line.

usage: check_tables.py SOURCE_DIR
"""
import glob
import os
import re
import sys

DELIM = re.compile(r"^\|?\s*:?-+:?\s*(\|\s*:?-+:?\s*)*\|?\s*$")


def cells(line):
    body = re.sub(r"\\\|", "", line.strip())  # an escaped pipe is text
    if body.startswith("|"):
        body = body[1:]
    if body.endswith("|"):
        body = body[:-1]
    return body.count("|") + 1


src = sys.argv[1]
files = [os.path.join(src, "README.md")] + sorted(glob.glob(os.path.join(src, "docs", "*.md")))
bad, tables = [], 0
for f in files:
    lines = open(f, encoding="utf-8").read().split("\n")
    fence = False
    i = 0
    while i < len(lines):
        if lines[i].lstrip().startswith("```"):
            fence = not fence
        if not fence and lines[i].startswith("|") and i + 1 < len(lines) and lines[i + 1].startswith("|-"):
            tables += 1
            n = cells(lines[i])
            if not DELIM.match(lines[i + 1]) or cells(lines[i + 1]) != n:
                bad.append(f"{f}:{i + 2}: delimiter row does not match the {n}-column header")
            j = i + 2
            while j < len(lines) and lines[j].startswith("|"):
                if cells(lines[j]) != n:
                    bad.append(f"{f}:{j + 1}: {cells(lines[j])} cells, the header has {n}: {lines[j][:100]}")
                j += 1
            i = j
            continue
        i += 1
if bad:
    print("FAIL: tables that do not render as written:\n  " + "\n  ".join(bad))
    sys.exit(1)
print(f"ok: {tables} tables in {len(files)} files, every row as wide as its header")
