"""Builds nashgrid._nashgrid with the repository's CMake project (the folder above this one)
and packages it with the pure-Python files: ``pip install --no-build-isolation ./python``.

Environment: NASHGRID_BUILD_DIR (CMake build folder to use and keep; default a temporary
one; one already configured is only built), CMAKE_BUILD_PARALLEL_LEVEL (jobs, default 2), NASHGRID_CMAKE_ARGS (more -D options)."""

import glob
import os
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if not os.path.exists(os.path.join(ROOT, "CMakeLists.txt")):
            raise RuntimeError(f"nashgrid: the CMake project is not at {ROOT} (install from the repository)")
        build = os.environ.get("NASHGRID_BUILD_DIR") or os.path.join(os.path.abspath(self.build_temp), "cmake")
        # A folder already configured (NASHGRID_BUILD_DIR kept from before, or a developer's
        # build tree with NASHGRID_PYTHON=ON) is only built; CMake re-runs itself if needed.
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            self.configure(build)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.check_call(["cmake", "--build", build, "--target", "_nashgrid", "-j", jobs])
        built = glob.glob(os.path.join(build, "python", "nashgrid", "_nashgrid*.so"))
        if len(built) != 1:
            raise RuntimeError(f"nashgrid: expected one built module in {build}/python/nashgrid, found {built}")
        out = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(out), exist_ok=True)
        shutil.copyfile(built[0], out)

    def configure(self, build):
        args = [
            "cmake",
            "-S",
            ROOT,
            "-B",
            build,
            "-DCMAKE_BUILD_TYPE=Release",
            "-DNASHGRID_PYTHON=ON",
            "-DNASHGRID_TESTS=OFF",
            "-DNASHGRID_BENCH=OFF",
            "-DNASHGRID_STATIC_COMMAND=OFF",
            f"-DPython3_EXECUTABLE={sys.executable}",
        ]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        args += shlex.split(os.environ.get("NASHGRID_CMAKE_ARGS", ""))
        subprocess.check_call(args)


setup(ext_modules=[CMakeExtension("nashgrid._nashgrid")], cmdclass={"build_ext": CMakeBuild})
