"""The wheel of the Python package kuka_kdl: setuptools (Debian's python3-setuptools and python3-wheel)
drives the project's CMake build. The metadata is in pyproject.toml, the version is CMake's.

`pip install --no-build-isolation .` configures a build of the library and the extension module alone
(KUKA_KDL_BUILD_TESTS=OFF, KUKA_KDL_PYTHON_WHEEL=ON: the library inside the package, the module's
RUNPATH $ORIGIN) in a temporary directory, at most 2 compile jobs, through ccache when it is installed,
installs CMake's component "python" there and hands the package to bdist_wheel. Every directory setuptools
writes (build/, the egg-info) is in that temporary directory too: the source tree is left as it was.
"""
import atexit
import os
import shutil
import subprocess
import sys
import tempfile

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE_DIR = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(SOURCE_DIR, "python"))
from install_helper import project_version  # noqa: E402  (python/install_helper.py)

MAX_JOBS = 2  # the reference machine has 2 cores, shared

# One scratch directory per setuptools run (pip runs each build step in a new process), removed at exit.
SCRATCH = tempfile.mkdtemp(prefix="kuka_kdl-wheel-")
atexit.register(shutil.rmtree, SCRATCH, ignore_errors=True)


class CMakeBuild(build_ext):
    """Builds the package with CMake and copies it into build_lib, where bdist_wheel takes it from."""

    def build_extension(self, ext):
        build_dir = os.path.join(SCRATCH, "cmake")
        stage = os.path.join(SCRATCH, "stage")
        configure = ["cmake", "-S", SOURCE_DIR, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                     "-DKUKA_KDL_BUILD_TESTS=OFF", "-DKUKA_KDL_PYTHON=ON", "-DKUKA_KDL_PYTHON_WHEEL=ON",
                     f"-DPython3_EXECUTABLE={sys.executable}"]
        if shutil.which("ccache") and "CMAKE_CXX_COMPILER_LAUNCHER" not in os.environ:
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        jobs = min(MAX_JOBS, os.cpu_count() or 1)
        self._run(configure)
        self._run(["cmake", "--build", build_dir, "--target", "kuka_kdl_python", "-j", str(jobs)])
        self._run(["cmake", "--install", build_dir, "--component", "python", "--prefix", stage])
        package = os.path.join(os.path.abspath(self.build_lib), "kuka_kdl")
        shutil.rmtree(package, ignore_errors=True)
        shutil.copytree(os.path.join(stage, "kuka_kdl"), package, symlinks=False)

    @staticmethod
    def _run(command):
        print(" ".join(command), flush=True)
        subprocess.run(command, check=True)


setup(
    version=project_version(SOURCE_DIR),
    # The module's name, so that the wheel is a platform wheel and top_level.txt says kuka_kdl; CMake builds it.
    ext_modules=[Extension("kuka_kdl._kuka_kdl", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={
        "egg_info": {"egg_base": SCRATCH},
        "build": {"build_base": os.path.join(SCRATCH, "build")},
        "bdist_wheel": {"bdist_dir": os.path.join(SCRATCH, "bdist")},
    },
    zip_safe=False,
)
