"""Builds the extension module gaitcycle._gaitcycle with CMake for `pip install .`.

CMake configures the source tree for the Python that runs this (sys.executable: a virtual
environment's own), builds the target gaitcycle_python alone, and the module and its
generated _build_info.py are copied beside the package's Python files. CMAKE_ARGS adds
arguments to CMake's configure step (e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache),
CMAKE_BUILD_PARALLEL_LEVEL sets the build's jobs, and GAITCYCLE_CMAKE_BUILD_DIR keeps the
CMake build in a folder of one's choice (default: setuptools' build_temp).
"""

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(gaitcycle\s+VERSION\s+([0-9.]+)", text).group(1)


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        package_dir = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        build_dir = Path(os.environ.get("GAITCYCLE_CMAKE_BUILD_DIR") or self.build_temp).resolve()
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DGAITCYCLE_PYTHON=ON",
            # The module alone: no tool, tests, benchmarks, examples or install rules.
            "-DGAITCYCLE_BUILD_CLI=OFF", "-DGAITCYCLE_BUILD_TESTS=OFF",
            "-DGAITCYCLE_BUILD_BENCHMARKS=OFF", "-DGAITCYCLE_BUILD_EXAMPLES=OFF",
            "-DGAITCYCLE_INSTALL=OFF",
        ] + shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", "gaitcycle_python"])
        built = build_dir / "python" / "gaitcycle"
        package_dir.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built / Path(self.get_ext_filename(ext.name)).name, package_dir)
        shutil.copy2(built / "_build_info.py", package_dir)


setup(
    version=project_version(),
    packages=["gaitcycle"],
    package_dir={"": "python"},
    ext_modules=[CMakeExtension("gaitcycle._gaitcycle")],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
