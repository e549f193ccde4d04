# SPDX-License-Identifier: MIT
"""The rotviz wheel's build step (pyproject.toml holds the metadata): the C++ extension
rotviz._rotviz is built by the project's CMake (target rotviz_python_ext) for the Python running
the build, and copied into the wheel.

ROTVIZ_CMAKE_BUILD_DIR names an existing build folder (configured for this Python) whose
extension is used; otherwise one is configured in build/wheel/ of the repository with no tests,
benchmarks or fuzzers (the `user` preset's settings)."""

import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
SOURCE = HERE.parent  # the repository: CMakeLists.txt
VERSION = re.search(r"project\(rotviz VERSION ([0-9.]+)", (SOURCE / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("ROTVIZ_CMAKE_BUILD_DIR")
        if build:
            build = Path(build).resolve()
        else:
            build = SOURCE / "build" / "wheel"
            subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                            "-DROTVIZ_BUILD_TESTS=OFF", "-DROTVIZ_BUILD_BENCH=OFF", "-DROTVIZ_BUILD_FUZZ=OFF",
                            "-DROTVIZ_PACKAGE_TESTS=OFF", f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "rotviz_python_ext"], check=True)
        built = build / "python" / "rotviz" / ("_rotviz" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.is_file():
            sys.exit(f"setup.py: {built} is missing: the build folder {build} is not configured for {sys.executable}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(version=VERSION, ext_modules=[Extension("rotviz._rotviz", sources=[])], cmdclass={"build_ext": CMakeBuild})
