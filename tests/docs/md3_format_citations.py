#!/usr/bin/env python3
"""tests/docs/md3_format_citations.py — every citation of the MD3 format reference names a section it has.

The reference's sections are its headings of the form "## §<id> — <title>" (any level from ## on).
The reference owns the "§" ids of the code: every "§<id>" in loaders/, renderer/ and tests/ must be
one of its heading ids (other documents in docs/ may use § for their own sources), and a citation (a line that mentions the reference's file name) must
name at least one section after the file name, on the same line. Fails when
  * docs/md3-format.md is missing, has no § headings, or has the same id twice;
  * a citing line names no § section at all, or names the file without its docs/ folder;
  * a "§<id>" anywhere in the code folders or on a citing line, or a cross-reference inside the reference itself, names an
    id that is not a heading;
  * fewer than MIN_CITATIONS citations are found (the code comments were dropped rather than fixed);
  * the reference names a test (`Suite.Name`, how its quirk entries pin each behaviour) that no
    TEST/TEST_F/TEST_P under tests/ defines.
Usage: md3_format_citations.py <repo root>. Python 3 standard library only.
"""
import pathlib
import re
import sys

DOC = "docs/md3-format.md"
DOC_NAME = "md3-format.md"
SCAN = ("loaders", "renderer", "tests", "docs")
CODE = ("loaders", "renderer", "tests")  # where every § is one of the reference's ids
SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".inc", ".txt", ".cmake", ".sh", ".py", ".md", ".toml"}
MIN_CITATIONS = 20

HEADING_RE = re.compile(r"^#{2,6}\s+§([a-z0-9]+(?:[.-][a-z0-9]+)*)\b")
SECTION_RE = re.compile(r"§([a-z0-9]+(?:[.-][a-z0-9]+)*)")
TEST_REF_RE = re.compile(r"`([A-Z][A-Za-z0-9]*)\.([A-Z][A-Za-z0-9_]*)`")
TEST_DEF_RE = re.compile(r"\bTEST(?:_F|_P)?\(\s*([A-Za-z0-9_]+)\s*,\s*([A-Za-z0-9_]+)\s*\)")
FULL_RE = re.compile(r"(?<![A-Za-z0-9_/.-])docs/md3-format\.md")


def heading_ids(doc_text, problems):
    ids = []
    for n, line in enumerate(doc_text.splitlines(), 1):
        m = HEADING_RE.match(line)
        if m:
            if m.group(1) in ids:
                problems.append(f"{DOC}:{n}: section id §{m.group(1)} is used twice")
            ids.append(m.group(1))
    return set(ids)


def main(argv):
    if len(argv) != 2:
        print("usage: md3_format_citations.py <repo root>", file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    this = pathlib.Path(__file__).resolve()
    doc = root / DOC
    if not doc.is_file():
        print(f"{DOC} is missing, but the code cites it")
        return 1
    problems = []
    doc_text = doc.read_text()
    ids = heading_ids(doc_text, problems)
    if not ids:
        problems.append(f"{DOC}: no '## §<id> — title' headings")
    # Cross-references inside the reference itself (headings define ids, other lines use them).
    for n, line in enumerate(doc_text.splitlines(), 1):
        if HEADING_RE.match(line):
            continue
        for sid in SECTION_RE.findall(line):
            if sid not in ids:
                problems.append(f"{DOC}:{n}: refers to §{sid}, which is not a section heading")

    # Tests the reference names must exist.
    defined = set()
    for f in (root / "tests").rglob("*.cpp"):
        defined.update(TEST_DEF_RE.findall(f.read_text(errors="replace")))
    named = 0
    for n, line in enumerate(doc_text.splitlines(), 1):
        for suite, name in TEST_REF_RE.findall(line):
            named += 1
            if (suite, name) not in defined:
                problems.append(f"{DOC}:{n}: names test {suite}.{name}, which no TEST under tests/ defines")
    if named == 0:
        problems.append(f"{DOC}: names no tests (each quirk should name the test that pins it)")

    citations = 0
    for top in SCAN:
        for f in sorted((root / top).rglob("*")):
            if not f.is_file() or f.suffix not in SUFFIXES or f.resolve() in (this, doc.resolve()):
                continue
            rel = f.relative_to(root)
            for n, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
                where = f"{rel}:{n}"
                if top not in CODE and DOC_NAME not in line:
                    continue
                for sid in SECTION_RE.findall(line):
                    if sid not in ids:
                        problems.append(f"{where}: names §{sid}, which is not a section heading of {DOC}")
                if DOC_NAME not in line:
                    continue
                citations += 1
                if not FULL_RE.search(line):
                    problems.append(f"{where}: cite the reference as {DOC} §<section>")
                if not SECTION_RE.search(line[line.index(DOC_NAME) + len(DOC_NAME):]):
                    problems.append(f"{where}: cites {DOC} without a §section on the same line")
    for p in problems:
        print(p)
    print(f"{DOC}: {len(ids)} sections, {citations} citations and {named} test names checked, "
          f"{len(problems)} problem(s)")
    if citations < MIN_CITATIONS:
        print(f"expected at least {MIN_CITATIONS} citations of {DOC}")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
