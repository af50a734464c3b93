#!/usr/bin/env python3
"""Fails on an #include that the layer table of docs/architecture.md does not allow.

Usage: check_layers.py SOURCE_DIR
Every .h/.cc under the table's folders is read; a quoted include of a project header
("folder/file.h" where folder is a top-level source folder) must name a folder the file's
row allows (the most specific row for the file's path) and none of the row's exceptions.
Angle-bracket includes (system and third-party) and generated headers are not checked.
"""
import os
import re
import sys

ROW = re.compile(r"^\|\s*`([a-z_/]+/)`\s*\|[^|]*\|([^|]*)\|([^|]*)\|\s*$")
TICKED = re.compile(r"`([a-z_/]+/)`")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def read_table(path):
    rows = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = ROW.match(line.strip())
            if not m:
                continue
            allowed = m.group(2).strip()
            rows[m.group(1)] = (
                None if allowed == "everything" else TICKED.findall(allowed),
                TICKED.findall(m.group(3)),
            )
    return rows


def row_for(rows, rel):
    best = None
    for folder in rows:
        if rel.startswith(folder) and (best is None or len(folder) > len(best)):
            best = folder
    return best


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    rows = read_table(os.path.join(root, "docs", "architecture.md"))
    if not rows:
        print("check_layers: no layer table in docs/architecture.md")
        return 1
    top_folders = {f.split("/")[0] + "/" for f in rows}
    problems, files = [], 0
    for folder in sorted({f.split("/")[0] for f in rows}):
        for dirpath, _, names in os.walk(os.path.join(root, folder)):
            for name in sorted(names):
                if not name.endswith((".h", ".cc")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                allowed, excepted = rows[row_for(rows, rel)]
                if allowed is None:
                    continue
                files += 1
                with open(path, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = m.group(1)
                        if target.split("/")[0] + "/" not in top_folders:
                            continue  # generated (fleet.h, scenario.pb.h) or a system header
                        ok = any(target.startswith(a) for a in allowed) and not any(
                            target.startswith(e) for e in excepted)
                        if not ok:
                            problems.append(f"{rel}:{number}: includes {target}, which the "
                                            f"row {row_for(rows, rel)} does not allow")
    for p in problems:
        print(p)
    print(f"check_layers: {files} files, {len(problems)} includes against the layer table")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
