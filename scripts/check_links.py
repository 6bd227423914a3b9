#!/usr/bin/env python3
"""Fails when a target includes a header whose code lives in a library it does not link.

    scripts/check_links.py SOURCE_DIR BUILD_DIR   exit 0: clean, 1: violations listed
    scripts/check_links.py --selftest             the checker's own cases (exit 0 when right)

A header's code is the library whose sources hold the .cpp beside it (engine/scene/x.h ->
engine/scene/x.cpp); a header without one is header-only and needs no link. A target must link
(directly or through its links) a library of every header its sources include, and of every
header those sources' own headers include. The targets, their sources and links come from
CMake's file API (codemodel-v2), which the top-level CMakeLists.txt asks for.
"""
import json
import pathlib
import re
import subprocess
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
PROJECT = ("engine/", "io/", "viewer/", "app/", "python/")


def read_codemodel(build):
    """{target: (set of source paths relative to the source dir, set of direct deps)}."""
    api = pathlib.Path(build) / ".cmake" / "api" / "v1"
    reply = api / "reply"
    index = sorted(reply.glob("index-*.json"))
    if not index:
        # CMake answers a query it found when it started; the one the first configure wrote
        # is answered by configuring once more.
        (api / "query").mkdir(parents=True, exist_ok=True)
        (api / "query" / "codemodel-v2").touch()
        subprocess.run(["cmake", str(build)], check=True, stdout=subprocess.DEVNULL)
        index = sorted(reply.glob("index-*.json"))
    if not index:
        sys.exit("check_links: no CMake file-API reply in %s (configure the build first)" % reply)
    model = json.loads((reply / next(o["jsonFile"] for o in
                                     json.loads(index[-1].read_text())["objects"]
                                     if o["kind"] == "codemodel")).read_text())
    config = model["configurations"][0]
    names = {t["id"]: t["name"] for t in config["targets"]}
    targets = {}
    for t in config["targets"]:
        data = json.loads((reply / t["jsonFile"]).read_text())
        sources = {s["path"] for s in data.get("sources", [])
                   if not s.get("isGenerated") and s["path"].startswith(PROJECT)}
        deps = {names[d["id"]] for d in data.get("dependencies", []) if d["id"] in names}
        targets[data["name"]] = (sources, deps)
    return targets


def violations(targets, read):
    """The problems of `targets` ({name: (sources, deps)}); read(path) gives a file's text or
    None when it does not exist."""
    owners = {}
    for name, (sources, _) in targets.items():
        for s in sources:
            owners.setdefault(s, set()).add(name)

    def closure(name):
        seen, todo = {name}, [name]
        while todo:
            for d in targets.get(todo.pop(), (set(), set()))[1]:
                if d not in seen:
                    seen.add(d)
                    todo.append(d)
        return seen

    found = []
    for name, (sources, _) in sorted(targets.items()):
        reach = closure(name)
        files = set(sources)
        for s in sources:  # a source's own header speaks for the target too
            if s.endswith(".cpp") and read(s[:-4] + ".h") is not None:
                files.add(s[:-4] + ".h")
        for f in sorted(files):
            text = read(f)
            if text is None:
                continue
            for inc in INCLUDE.findall(text):
                if not inc.startswith(PROJECT) or not inc.endswith(".h"):
                    continue
                code = owners.get(inc[:-2] + ".cpp")
                if code and not (code & reach):
                    found.append("%s: %s includes %s, whose code is in %s, which %s does not link"
                                 % (name, f, inc, " or ".join(sorted(code)), name))
    return found


def selftest():
    files = {"engine/a.h": "", "engine/a.cpp": '#include "engine/a.h"\n',
             "viewer/ui/p.cpp": '#include "viewer/render/r.h"\n#include "engine/a.h"\n',
             "viewer/render/r.h": '#include "engine/only_header.h"\n',
             "viewer/render/r.cpp": '#include "viewer/render/r.h"\n'}
    targets = {"eng": ({"engine/a.cpp"}, set()),
               "render": ({"viewer/render/r.cpp"}, {"eng"}),
               "ui": ({"viewer/ui/p.cpp"}, {"eng"})}
    got = violations(targets, files.get)
    assert len(got) == 1 and "ui: viewer/ui/p.cpp includes viewer/render/r.h" in got[0], got
    targets["ui"] = ({"viewer/ui/p.cpp"}, {"render"})  # linked through render: clean
    assert violations(targets, files.get) == [], violations(targets, files.get)
    print("check_links selftest: ok")


def main():
    if sys.argv[1:] == ["--selftest"]:
        selftest()
        return 0
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    root = pathlib.Path(sys.argv[1])

    def read(path):
        p = root / path
        return p.read_text(errors="replace") if p.is_file() else None

    targets = read_codemodel(sys.argv[2])
    found = violations(targets, read)
    for v in found:
        print(v)
    print("check_links: %d targets, %d problems" % (len(targets), len(found)))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
