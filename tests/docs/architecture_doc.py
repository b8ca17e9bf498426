#!/usr/bin/env python3
"""tests/docs/architecture_doc.py — docs/architecture.md's module and library tables against the code.

Reads the two tables of docs/architecture.md:
  * "## Modules": | module | owns | depends on | third-party |, one module folder per row;
  * "## Third-party libraries": | library | CMake target | home modules | what for |.
Fails when the module rows are not exactly the module folders that exist (loaders/* and renderer/*
with a CMakeLists.txt), when a row's "depends on" is not exactly the module's direct md3r_* DEPS, when
its "third-party" is not exactly the libraries its files include, when a library's "home modules" are
not exactly the modules that include it, or when a library that include_graph.py knows has no row.
The facts come from include_graph.py (same folder), so this test and docs.include_graph agree.
Usage: architecture_doc.py <repo root>. Python 3 standard library only.
"""
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import include_graph  # noqa: E402

DOC = "docs/architecture.md"
NONE = {"—", "-", ""}


def table_after(text, heading):
    """Rows (lists of cell strings) of the first Markdown table after `heading`, header row dropped."""
    lines = text.splitlines()
    try:
        i = next(k for k, l in enumerate(lines) if l.strip() == heading)
    except StopIteration:
        return None
    rows = []
    for line in lines[i + 1:]:
        s = line.strip()
        if s.startswith("## "):
            break
        if not s.startswith("|"):
            if rows:
                break
            continue
        cells = [c.strip() for c in s.strip("|").split("|")]
        if all(re.fullmatch(r":?-+:?", c) for c in cells):
            continue
        rows.append(cells)
    return rows[1:] if rows else []


def code_names(cell):
    return re.findall(r"`([^`]+)`", cell)


def labels(cell):
    return set() if cell.strip() in NONE else {x.strip() for x in cell.split(",") if x.strip()}


def main(argv):
    if len(argv) != 2:
        print("usage: architecture_doc.py <repo root>", file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    doc = root / DOC
    if not doc.is_file():
        print(f"{DOC} is missing")
        return 1
    text = doc.read_text()
    modules, problems = include_graph.scan(root)
    short = {folder.split("/", 1)[1]: folder for folder in modules}  # "md3" -> "loaders/md3"
    by_name = {m.name: m for m in modules.values()}

    mod_rows = table_after(text, "## Modules")
    if mod_rows is None:
        problems.append(f"{DOC}: no '## Modules' section")
        mod_rows = []
    listed = {}
    for row in mod_rows:
        if len(row) != 4:
            problems.append(f"{DOC}: module row needs 4 cells (module | owns | depends on | third-party): {row}")
            continue
        names = code_names(row[0])
        if len(names) != 1:
            problems.append(f"{DOC}: module cell must name exactly one `group/folder`: {row[0]}")
            continue
        folder = names[0]
        if folder in listed:
            problems.append(f"{DOC}: {folder} is listed twice")
        listed[folder] = row
    for folder in sorted(set(modules) - set(listed)):
        problems.append(f"{DOC}: module {folder} exists but is not in the module table")
    for folder in sorted(set(listed) - set(modules)):
        problems.append(f"{DOC}: the module table lists {folder}, which is not a module folder")

    for folder, row in sorted(listed.items()):
        m = modules.get(folder)
        if m is None:
            continue
        documented = set(code_names(row[2]))
        unknown = sorted(d for d in documented if d not in short)
        for d in unknown:
            problems.append(f"{DOC}: {folder} depends on `{d}`, which is not a module")
        declared = {by_name[d].folder.split("/", 1)[1] for d in m.deps if d in by_name}
        if documented - set(unknown) != declared:
            problems.append(f"{DOC}: {folder} 'depends on' says {sorted(documented)}, its CMakeLists.txt "
                            f"declares {sorted(declared)}")
        included = set(m.libraries)
        if labels(row[3]) != included:
            problems.append(f"{DOC}: {folder} third-party says {sorted(labels(row[3]))}, its files include "
                            f"{sorted(included)}")

    lib_rows = table_after(text, "## Third-party libraries")
    if lib_rows is None:
        problems.append(f"{DOC}: no '## Third-party libraries' section")
        lib_rows = []
    lib_listed = {}
    for row in lib_rows:
        if len(row) != 4:
            problems.append(f"{DOC}: library row needs 4 cells (library | CMake target | home modules | what for): {row}")
            continue
        lib = row[0].strip()
        if lib not in include_graph.THIRD_PARTY:
            problems.append(f"{DOC}: library '{lib}' is not one include_graph.py knows "
                            f"({', '.join(include_graph.THIRD_PARTY)})")
            continue
        lib_listed[lib] = row
        homes = set(code_names(row[2]))
        actual = {f for f, m in modules.items() if lib in m.libraries}
        if homes != actual:
            problems.append(f"{DOC}: {lib} homes say {sorted(homes)}, the includes say {sorted(actual)}")
    for lib in include_graph.THIRD_PARTY:
        if lib not in lib_listed:
            problems.append(f"{DOC}: no row for third-party library '{lib}'")

    for p in problems:
        print(p)
    print(f"{DOC}: {len(listed)} module rows, {len(lib_listed)} library rows checked, {len(problems)} problem(s)")
    return 1 if problems or not listed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
