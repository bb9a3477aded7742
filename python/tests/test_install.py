"""`cmake --install` puts an importable package into <prefix>/lib/python3/dist-packages."""

import os
import shutil
import subprocess
import sys

import pytest


def test_cmake_install_gives_an_importable_package(tmp_path):
    build = os.environ.get("SEASTRIP_BUILD_DIR")
    cmake = shutil.which("cmake")
    if not build or not cmake:
        pytest.skip("needs SEASTRIP_BUILD_DIR (set by ctest) and cmake")
    subprocess.run([cmake, "--install", build, "--prefix", str(tmp_path)], check=True, capture_output=True)
    site = tmp_path / "lib" / "python3" / "dist-packages"
    assert (site / "seastrip" / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)  # and run from tmp_path: '' on sys.path must not find the build tree's package
    out = subprocess.run([sys.executable, "-c", "import seastrip, os; print(os.path.dirname(seastrip.__file__))"],
                         env=env, cwd=tmp_path, check=True, capture_output=True, text=True).stdout.strip()
    assert out == str(site / "seastrip")
