#!/usr/bin/env python3
"""tests/docs/include_graph.py — the include graph of the modules against their CMake declarations.

A module is a folder under loaders/ or renderer/ with a CMakeLists.txt that calls
md3r_add_module(md3r_<folder> SOURCES ... DEPS ...) (cmake/Module.cmake). Fails when
  * a module's sources include "loaders/<m>/..." or "renderer/<m>/..." of another module that is not
    one of its direct DEPS (or of a folder that is not a module);
  * a module includes a third-party header (THIRD_PARTY below) without declaring one of that
    library's CMake targets in its DEPS;
  * a module declares an md3r_* module it never includes, or one that does not exist, or a
    third-party target whose headers it never includes (a stale declaration: the CMake graph must
    be the include graph, which docs/architecture.md shows);
  * a module's CMakeLists.txt has no md3r_add_module call or names it other than md3r_<folder>;
  * an include breaks one of the layering RULES of docs/architecture.md (below).
Usage: include_graph.py <repo root>. Python 3 standard library only; also imported by
architecture_doc.py, which checks docs/architecture.md against the same facts.
"""
import pathlib
import re
import sys

GROUPS = ("loaders", "renderer")
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".inc"}

# Library label (as docs/architecture.md spells it) -> (header prefixes, CMake targets that provide it).
THIRD_PARTY = {
    "GLM": (("glm/",), ("glm::glm",)),
    "TBB": (("tbb/", "oneapi/tbb"), ("TBB::tbb",)),
    "Embree 3": (("embree3/",), ("embree",)),
    "OpenImageIO": (("OpenImageIO/",), ("OpenImageIO::OpenImageIO", "OpenImageIO::OpenImageIO_Util")),
    "OpenEXR": (("OpenEXR/", "Imath/"), ("OpenEXR::OpenEXR", "Imath::Imath")),
    "libzip": (("zip.h", "zipconf.h"), ("libzip::zip",)),
    "toml++": (("toml++/",), ("tomlplusplus::tomlplusplus",)),
    "CLI11": (("CLI/",), ("CLI11::CLI11",)),
    "tinygltf": (("tiny_gltf.h", "tinygltf/"), ("TinyGLTF::TinyGLTF",)),
    "nlohmann-json": (("nlohmann/",), ("nlohmann_json::nlohmann_json",)),
}

# (who, which included folders are forbidden, why) — the rules of docs/architecture.md.
RULES = (
    (re.compile(r"^loaders/"), re.compile(r"^renderer/"), "loaders never include renderer headers"),
    (re.compile(r"^renderer/integrator$"), re.compile(r"^(loaders/(?!base$)|renderer/anim$)"),
     "the integrator includes no loader but loaders/base, and not renderer/anim"),
)

INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
PROJECT_RE = re.compile(r"^(loaders|renderer)/([A-Za-z0-9_]+)/")
ADD_MODULE_RE = re.compile(r"md3r_add_module\s*\(([^)]*)\)", re.S)
KEYWORDS = {"SOURCES", "DEPS"}


def strip_cmake_comments(text):
    return "\n".join(line.split("#", 1)[0] for line in text.splitlines())


def parse_module_cmake(path):
    """(name, deps) of the md3r_add_module call in a module's CMakeLists.txt, or None."""
    calls = ADD_MODULE_RE.findall(strip_cmake_comments(path.read_text()))
    if len(calls) != 1:
        return None
    tokens = calls[0].split()
    if not tokens:
        return None
    name, deps, key = tokens[0], [], None
    for tok in tokens[1:]:
        if tok in KEYWORDS:
            key = tok
        elif key == "DEPS":
            deps.append(tok)
    return name, deps


def strip_cpp_comments(text):
    # Good enough for include lines: drop /* ... */ blocks and // line comments.
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def library_of(header):
    for label, (prefixes, _targets) in THIRD_PARTY.items():
        for p in prefixes:
            if header == p or (p.endswith("/") and header.startswith(p)):
                return label
    return None


def library_of_target(target):
    for label, (_prefixes, targets) in THIRD_PARTY.items():
        if target in targets:
            return label
    return None


class Module:
    def __init__(self, folder, name, deps):
        self.folder = folder          # "renderer/film"
        self.name = name              # "md3r_film"
        self.deps = deps              # direct DEPS, as written
        self.module_includes = {}     # other module folder -> [(file, line)]
        self.libraries = {}           # library label -> [(file, line)]
        self.unknown_project = []     # (file, line, header) naming a folder that is not a module


def scan(root):
    """Modules keyed by folder ("loaders/md3"), plus a list of problems found while reading CMake."""
    root = pathlib.Path(root)
    modules, problems = {}, []
    for group in GROUPS:
        for d in sorted((root / group).iterdir()):
            cml = d / "CMakeLists.txt"
            if not d.is_dir() or not cml.is_file():
                continue
            folder = f"{group}/{d.name}"
            parsed = parse_module_cmake(cml)
            if parsed is None:
                problems.append(f"{folder}/CMakeLists.txt: expected exactly one md3r_add_module(...) call")
                continue
            name, deps = parsed
            if name != f"md3r_{d.name}":
                problems.append(f"{folder}/CMakeLists.txt: module is named {name}, expected md3r_{d.name}")
            modules[folder] = Module(folder, name, deps)
    for m in modules.values():
        for f in sorted((root / m.folder).rglob("*")):
            if f.suffix not in SOURCE_SUFFIXES or not f.is_file():
                continue
            text = strip_cpp_comments(f.read_text(errors="replace"))
            for match in INCLUDE_RE.finditer(text):
                line = text.count("\n", 0, match.start()) + 1
                where = (str(f.relative_to(root)), line)
                header = match.group(2)
                pm = PROJECT_RE.match(header)
                if pm:
                    other = f"{pm.group(1)}/{pm.group(2)}"
                    if other == m.folder:
                        continue
                    if other not in modules:
                        m.unknown_project.append((*where, header))
                    else:
                        m.module_includes.setdefault(other, []).append(where)
                    continue
                if match.group(1) == "<":
                    lib = library_of(header)
                    if lib:
                        m.libraries.setdefault(lib, []).append(where)
    return modules, problems


def declared_libraries(m):
    return {lib for lib in (library_of_target(t) for t in m.deps) if lib}


def check(root):
    modules, problems = scan(root)
    for m in modules.values():
        for file, line, header in m.unknown_project:
            problems.append(f"{file}:{line}: includes \"{header}\", which is not in a module folder")
        for other, wheres in sorted(m.module_includes.items()):
            for who, forbidden, why in RULES:
                if who.search(m.folder) and forbidden.search(other):
                    file, line = wheres[0]
                    problems.append(f"{file}:{line}: {m.folder} includes {other}/: {why}")
            dep = modules[other].name
            if dep not in m.deps:
                file, line = wheres[0]
                problems.append(f"{file}:{line}: {m.name} includes {other}/ but does not declare {dep} "
                                f"in {m.folder}/CMakeLists.txt ({len(wheres)} include(s))")
        included = {modules[o].name for o in m.module_includes}
        known = {x.name for x in modules.values()}
        for dep in m.deps:
            if dep.startswith("md3r_") and dep not in known:
                problems.append(f"{m.folder}/CMakeLists.txt: {m.name} declares {dep}, which is not a module")
            elif dep.startswith("md3r_") and dep not in included:
                problems.append(f"{m.folder}/CMakeLists.txt: {m.name} declares {dep} but none of its files "
                                f"include headers of it")
        declared = declared_libraries(m)
        for lib, wheres in sorted(m.libraries.items()):
            if lib not in declared:
                file, line = wheres[0]
                problems.append(f"{file}:{line}: {m.name} includes {lib} headers but does not declare "
                                f"{' or '.join(THIRD_PARTY[lib][1])} ({len(wheres)} include(s))")
        for lib in sorted(declared - set(m.libraries)):
            problems.append(f"{m.folder}/CMakeLists.txt: {m.name} declares {lib} but none of its files "
                            f"include {lib} headers")
    return modules, problems


def main(argv):
    if len(argv) != 2:
        print("usage: include_graph.py <repo root>", file=sys.stderr)
        return 2
    modules, problems = check(argv[1])
    edges = sum(len(m.module_includes) for m in modules.values())
    for p in problems:
        print(p)
    print(f"include graph: {len(modules)} modules, {edges} module edges included, "
          f"{len(problems)} problem(s)")
    if len(modules) < 10:
        print("expected at least 10 modules under loaders/ and renderer/")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
