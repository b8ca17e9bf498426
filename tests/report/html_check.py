#!/usr/bin/env python3
"""tests/report/html_check.py — a strict validity check of a self-contained HTML page (the batch report).

Usage: html_check.py PAGE.html   (exit 0: valid; 1: problems, one per line on stderr)

Checks, with the standard library's html.parser:
  * the page starts with <!DOCTYPE html> and has exactly one html, head, title and body element
    (outside SVG, where <title> is a shape's tooltip);
  * every non-void element is closed, in order (no stray or crossing end tags, nothing left open);
  * void elements (img, meta, br, ...) have no end tag; attributes are not repeated; ids are unique;
  * it is self-contained: no <script>, no <link>, no <iframe>, and no src/href that names a network
    address (http:, https:, //host) — images are data: URIs or relative links.
"""
import sys
from html.parser import HTMLParser

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}
FORBIDDEN = {"script", "link", "iframe", "object", "embed"}
ONCE = ("html", "head", "title", "body")


class StrictChecker(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack = []
        self.problems = []
        self.counts = {}
        self.ids = set()
        self.doctype = False
        self.seen_tag = False

    def where(self):
        line, col = self.getpos()
        return f"line {line}, column {col + 1}"

    def handle_decl(self, decl):
        if decl.lower() == "doctype html" and not self.seen_tag:
            self.doctype = True

    def check_attrs(self, tag, attrs):
        names = [a for a, _ in attrs]
        for a in set(names):
            if names.count(a) > 1:
                self.problems.append(f"{self.where()}: <{tag}> repeats attribute {a}")
        for a, v in attrs:
            v = (v or "").strip().lower()
            if a == "id":
                if v in self.ids:
                    self.problems.append(f"{self.where()}: duplicate id {v!r}")
                self.ids.add(v)
            if a in ("src", "href") and (v.startswith("http:") or v.startswith("https:") or v.startswith("//")):
                self.problems.append(f"{self.where()}: <{tag} {a}> names a network address: {v[:60]}")

    def handle_starttag(self, tag, attrs):
        self.seen_tag = True
        if not any(t == "svg" for t, _ in self.stack):  # an SVG <title> is the tooltip of a shape
            self.counts[tag] = self.counts.get(tag, 0) + 1
        if tag in FORBIDDEN:
            self.problems.append(f"{self.where()}: <{tag}> is not allowed in a self-contained page")
        self.check_attrs(tag, attrs)
        if tag not in VOID:
            self.stack.append((tag, self.where()))

    def handle_startendtag(self, tag, attrs):
        # <x/>: fine for void elements and inside SVG (foreign content); not for HTML containers.
        self.seen_tag = True
        self.counts[tag] = self.counts.get(tag, 0) + 1
        self.check_attrs(tag, attrs)
        in_svg = any(t == "svg" for t, _ in self.stack)
        if tag not in VOID and not in_svg:
            self.problems.append(f"{self.where()}: <{tag}/> self-closed outside SVG")

    def handle_endtag(self, tag):
        if tag in VOID:
            self.problems.append(f"{self.where()}: end tag </{tag}> of a void element")
            return
        if not self.stack:
            self.problems.append(f"{self.where()}: stray end tag </{tag}>")
            return
        top, opened = self.stack[-1]
        if top != tag:
            self.problems.append(f"{self.where()}: </{tag}> closes <{top}> opened at {opened}")
            if any(t == tag for t, _ in self.stack):
                while self.stack and self.stack[-1][0] != tag:
                    self.stack.pop()
                self.stack.pop()
            return
        self.stack.pop()


def check(text):
    p = StrictChecker()
    p.feed(text)
    p.close()
    problems = list(p.problems)
    if not p.doctype:
        problems.append("the page does not start with <!DOCTYPE html>")
    for tag, opened in p.stack:
        problems.append(f"<{tag}> opened at {opened} is never closed")
    for tag in ONCE:
        if p.counts.get(tag, 0) != 1:
            problems.append(f"<{tag}> appears {p.counts.get(tag, 0)} times (expected once)")
    return problems


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        problems = check(f.read())
    for line in problems:
        print(f"{argv[1]}: {line}", file=sys.stderr)
    if not problems:
        print(f"{argv[1]}: valid")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
