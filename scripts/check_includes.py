#!/usr/bin/env python3
"""Fails on an include that breaks the layering of docs/ARCHITECTURE.md.

    scripts/check_includes.py [ROOT]     exit 0: clean, 1: violations listed

Each source file's folder is a room; a room may include only the project folders in its row
of RULES, and no third-party header of FORBIDDEN for it. An exception is named in EXCEPTIONS
with its reason, so it shows in review instead of hiding.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[1])
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)

# room prefix -> project folders it may include (longest prefix wins).
RULES = {
    "engine/gsnet/net/": ["engine/"],
    "engine/": ["engine/"],
    "io/plugins/": ["engine/", "io/formats/", "io/plugins/"],
    # The reader plugins' C ABI is the one header formats/ shares with io/plugins/.
    "io/formats/": ["engine/", "io/formats/", "io/plugins/cloud_plugin_abi.h"],
    "io/annotation/": ["engine/", "io/"],
    "io/dataset/": ["engine/", "io/"],
    "io/": ["engine/", "io/"],
    "viewer/render/": ["engine/", "viewer/render/"],
    "viewer/ui/": ["engine/", "viewer/ui/"],
    "viewer/window/": ["engine/", "viewer/"],
    "viewer/": ["engine/", "io/", "viewer/"],
    "app/session/": ["engine/", "io/", "viewer/", "app/session/"],
    "app/controller/": ["engine/", "io/", "viewer/", "app/session/", "app/controller/"],
    "app/server/": ["engine/", "io/", "viewer/", "app/session/", "app/controller/", "app/server/"],
    "app/cli/": ["engine/", "io/", "viewer/", "app/"],
    "python/": ["engine/", "io/", "app/session/", "python/"],
    "bench/": ["engine/", "io/", "viewer/", "app/", "bench/", "tests/support/"],
}
PROJECT = ("engine/", "io/", "viewer/", "app/", "python/", "tests/", "bench/", "shaders/")

# Third-party headers each room must not see (prefix match on the include path).
GL = ("GL/", "GLES", "EGL/", "glad/", "epoxy/")
FORBIDDEN = {
    "engine/gsnet/net/": GL + ("imgui", "CLI/", "pcl/", "open3d/", "GLFW/", "pybind11/"),
    "engine/": GL + ("imgui", "CLI/", "pcl/", "open3d/", "GLFW/", "pybind11/", "torch/",
                     "ATen/", "png.h", "zip.h", "matio.h", "nlohmann/"),
    "io/plugins/": GL + ("imgui", "CLI/", "GLFW/"),
    "io/formats/": GL + ("imgui", "CLI/", "pcl/", "open3d/", "GLFW/", "torch/"),
    "io/annotation/": GL + ("imgui", "CLI/", "pcl/", "open3d/", "GLFW/", "torch/"),
    "io/dataset/": GL + ("imgui", "CLI/", "pcl/", "open3d/", "GLFW/", "torch/"),
    "io/": GL + ("imgui", "CLI/", "pcl/", "open3d/", "GLFW/", "torch/"),
    "viewer/render/": ("imgui", "CLI/", "pcl/", "open3d/", "torch/"),
    "viewer/ui/": ("CLI/", "pcl/", "open3d/", "torch/", "GLFW/", "GL/", "EGL/"),
    "viewer/": ("CLI/", "pcl/", "open3d/", "torch/"),
    "app/session/": ("CLI/", "imgui", "pcl/", "open3d/", "torch/") + GL,
    "app/controller/": ("CLI/", "pcl/", "open3d/", "torch/") + GL,
    "app/server/": ("CLI/", "imgui", "pcl/", "open3d/", "torch/") + GL,
    "app/cli/": ("pcl/", "open3d/", "torch/"),
    "python/": ("CLI/", "torch/"),
}
# cpp-httplib belongs to app/server/ alone (the server is one caller among three).
for _room in FORBIDDEN:
    if _room != "app/server/":
        FORBIDDEN[_room] = FORBIDDEN[_room] + ("httplib",)

# file -> (include, why). Keep this short; each entry is debt with a plan.
EXCEPTIONS = {
    ("viewer/ui/ui_helpers.cpp", "viewer/render/gl_context.h"):
        "ImGui's OpenGL3 backend draws the panels; the font atlas's nearest sampling is the one "
        "GL call they share with the renderer (graspscope_ui links graspscope_render for it)",
}


def room(path):
    best = None
    for prefix in RULES:
        if path.startswith(prefix) and (best is None or len(prefix) > len(best)):
            best = prefix
    return best


def main():
    problems = []
    for f in sorted(ROOT.rglob("*")):
        if f.suffix not in (".h", ".hpp", ".cpp", ".cc") or not f.is_file():
            continue
        rel = f.relative_to(ROOT).as_posix()
        if rel.startswith(("build", "tests/", "out/")):
            continue
        r = room(rel)
        if r is None:
            continue
        for inc in INCLUDE.findall(f.read_text(errors="replace")):
            if (rel, inc) in EXCEPTIONS:
                continue
            if inc.startswith(PROJECT):
                if not any(inc.startswith(a) for a in RULES[r]):
                    problems.append("%s: includes %s (%s may include %s)"
                                    % (rel, inc, r, ", ".join(RULES[r])))
            elif any(inc.startswith(b) for b in FORBIDDEN.get(r, ())):
                problems.append("%s: includes <%s>, which %s must not see" % (rel, inc, r))
    for p in problems:
        print(p)
    if problems:
        print("check_includes: %d include(s) break docs/ARCHITECTURE.md's rules" % len(problems))
        return 1
    print("check_includes: every include follows docs/ARCHITECTURE.md's rules")
    return 0


if __name__ == "__main__":
    sys.exit(main())
