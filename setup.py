"""Builds graspscope's compiled half with CMake for `pip install --no-build-isolation .`.

The CMake tree is $GRASPSCOPE_BUILD_DIR or build/ (the one scripts/setup.sh makes, so an
install after setup.sh compiles nothing new). The wheel holds, inside the package folder,
_graspscope*.so, lib/graspscope/ (the GSNet, PLY and PCD plugins) and share/graspscope/ (the
shipped model): the layout io/formats/install_layout.h searches.
"""
import os
import pathlib
import shutil
import subprocess

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = pathlib.Path(__file__).resolve().parent
PLUGINS = ("graspscope_gsnet_net", "graspscope_ply", "graspscope_pcd")


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("GRASPSCOPE_BUILD_DIR", SOURCE / "build")).resolve()
        jobs = os.environ.get("GRASPSCOPE_JOBS", str(len(os.sched_getaffinity(0))))
        if not (build / "CMakeCache.txt").exists():
            subprocess.check_call(["cmake", "-S", str(SOURCE), "-B", str(build),
                                   "-DCMAKE_BUILD_TYPE=Release"])
        subprocess.check_call(["cmake", "--build", str(build), "-j", jobs, "--target",
                               "_graspscope", *PLUGINS])
        module = next((build / "python" / "graspscope").glob("_graspscope*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(module, target)
        plugins = target.parent / "lib" / "graspscope"
        plugins.mkdir(parents=True, exist_ok=True)
        for name in PLUGINS:
            lib = build / "lib" / ("lib%s.so" % name)
            if lib.exists():  # the GSNet plugin needs LibTorch; without it detect() says so
                shutil.copy2(lib, plugins / lib.name)
        models = target.parent / "share" / "graspscope" / "models"
        models.mkdir(parents=True, exist_ok=True)
        shutil.copy2(SOURCE / "assets" / "models" / "gsnet_small.pt", models)


setup(ext_modules=[Extension("graspscope._graspscope", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
