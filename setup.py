"""pip install . (docs/INSTALL.md, "pip"): builds the Python module `springopt` through CMake
(target springopt_python, python/CMakeLists.txt) for the Python that runs pip, and installs the
module, its type stub springopt.pyi beside it, and the shipped problems and catalogues under
PREFIX/share/springopt (the same relative layout, so the problems find their catalogues).

Offline with Debian's packages: python3 -m venv --system-site-packages V (numpy, wheel and the
build dependencies come from Debian), then V/bin/python -m pip install --no-build-isolation .
SPRINGOPT_CMAKE_BUILD_DIR=DIR builds in an existing CMake build folder instead of a fresh one
under build-pip/ (the test suite's shortcut: its folder already holds the module).
"""
import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
os.makedirs(os.path.join(HERE, "build-pip"), exist_ok=True)  # egg_base (setup.cfg)
VERSION = re.search(r"project\(springopt VERSION ([0-9.]+)", open(os.path.join(HERE, "CMakeLists.txt")).read()).group(1)


class CMakeBuild(build_ext):
    """Configures and builds springopt_python with CMake, then copies the module and its stub."""

    def build_extension(self, ext):
        build = os.environ.get("SPRINGOPT_CMAKE_BUILD_DIR") or os.path.join(HERE, "build-pip", "cmake")
        if not os.environ.get("SPRINGOPT_CMAKE_BUILD_DIR"):
            args = ["cmake", "-S", HERE, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DSPRINGOPT_BUILD_TESTS=OFF",
                    "-DSPRINGOPT_PYTHON=ON", "-DPython3_EXECUTABLE=" + sys.executable]
            if shutil.which("ccache"):
                args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            subprocess.run(args, check=True)
        subprocess.run(["cmake", "--build", build, "--target", "springopt_python", "-j", str(os.cpu_count() or 1)], check=True)
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        built = glob.glob(os.path.join(build, "python", "springopt*.so"))
        if len(built) != 1:
            raise RuntimeError("expected one springopt*.so in %s/python, found %s" % (build, built))
        shutil.copyfile(built[0], target)
        shutil.copyfile(os.path.join(HERE, "python", "springopt.pyi"), os.path.join(os.path.dirname(target), "springopt.pyi"))


def data(folder):
    files = sorted(f for f in glob.glob(os.path.join(folder, "*")) if os.path.isfile(f))
    return ("share/springopt/" + folder, files)


os.chdir(HERE)
setup(
    name="springopt",
    version=VERSION,
    description="Chooses the helical compression spring of a cable-driven hybrid joint (Python module)",
    ext_modules=[Extension("springopt", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    data_files=[data("problems"), data("catalogs")],
    install_requires=[],  # numpy: Debian's python3-numpy (a system-site-packages venv sees it)
    zip_safe=False,
)
