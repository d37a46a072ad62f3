"""setuptools front end of the Python module: configures and builds the `python` target with
CMake (the library, static, goes inside the extension) and packages build/python/viscomp.

    pip install --no-build-isolation --no-index .

The interpreter running pip is the one the module is built for. CMAKE_ARGS adds options.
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

HERE = Path(__file__).resolve().parent


def project_version():
    text = (HERE / "CMakeLists.txt").read_text()
    return re.search(r"project\(viscomp VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = Path(self.build_temp).resolve() / "cmake"
        build.mkdir(parents=True, exist_ok=True)
        args = [
            "cmake", "-S", str(HERE), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython3_EXECUTABLE={sys.executable}", "-DVC_BUILD_TESTS=OFF", "-DVC_BUILD_BENCH=OFF",
            "-DVC_BUILD_EXAMPLES=OFF", "-DVC_BUILD_PYTHON=ON",
        ] + shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.run(args, check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "python"], check=True)
        # The extension where setuptools expects it, and the package's Python files beside it.
        built = build / "python" / "viscomp"
        dest = Path(self.get_ext_fullpath(ext.name)).resolve()
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(next(built.glob("_viscomp*.so")), dest)
        for f in built.iterdir():
            if f.suffix in (".py", ".pyi") or f.name == "py.typed":
                shutil.copy2(f, dest.parent / f.name)


setup(
    version=project_version(),
    packages=["viscomp"],
    package_dir={"viscomp": "python/viscomp"},
    package_data={"viscomp": ["*.pyi", "py.typed"]},
    ext_modules=[Extension("viscomp._viscomp", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
