"""The C++ side: the core's own tests (float and double, no heap, NaN) under ASan and UBSan
(all but the general 6R solver's float program: tests/cpp/CMakeLists.txt says why), and a
consumer project that finds the installed CMake package and includes <geoik/geoik.hpp>."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.skipif(shutil.which("cmake") is None, reason="needs cmake")


def run(*cmd):
    result = subprocess.run(cmd, capture_output=True, text=True)
    assert result.returncode == 0, f"{' '.join(map(str, cmd))}\n{result.stdout}\n{result.stderr}"
    return result.stdout


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """The CMake package installed into a prefix (headers and config files: nothing to build).
    The C++ tests run in the sanitizer build below, not a second time in a Release build:
    the Python tests run the same code compiled with -O3 for SSE2, AVX2 and AVX-512, and the
    consumer below in a Release build of its own, double and float."""
    build, prefix = tmp_path_factory.mktemp("build"), tmp_path_factory.mktemp("prefix")
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    run("cmake", "-S", ROOT, "-B", build, *generator, "-DCMAKE_BUILD_TYPE=Release",
        f"-DCMAKE_INSTALL_PREFIX={prefix}", "-DGEOIK_BUILD_TESTS=OFF", "-DGEOIK_INSTALL=ON")
    run("cmake", "--install", build)
    return build, prefix


def test_core_tests_under_address_and_undefined_behaviour_sanitizers(tmp_path):
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    # -Og -g1: the sanitizers need no more (line tables name the place of a report). Measured
    # here, the whole build and run: -Og 465 CPU-s to compile and 45 s to run, -O1 595 and
    # 30 s (-O0: 259 s to compile with three families, 435 s to run; RelWithDebInfo's -O2 -g
    # twice -O1's compile).
    run("cmake", "-S", ROOT, "-B", tmp_path, *generator, "-DCMAKE_BUILD_TYPE=RelWithDebInfo",
        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-Og -g1 -DNDEBUG",
        "-DGEOIK_BUILD_TESTS=ON", "-DGEOIK_INSTALL=OFF", "-DGEOIK_SANITIZE=ON")
    run("cmake", "--build", tmp_path, "--parallel", str(os.cpu_count() or 2),
        "--target", "all", "geoik_test_instantiate")
    # The three programs side by side: 55 s against 72 s one after another (measured here on
    # an idle machine; the core program alone takes the 55).
    out = run("ctest", "--test-dir", tmp_path, "--output-on-failure", "--parallel",
              str(os.cpu_count() or 2))
    assert "100% tests passed" in out and "out of 3" in out  # all three programs


def test_consumer_finds_installed_package(installed, tmp_path):
    _, prefix = installed
    generator = ["-G", "Ninja"] if shutil.which("ninja") else []
    run("cmake", "-S", ROOT / "tests" / "consumer", "-B", tmp_path, *generator,
        f"-DCMAKE_PREFIX_PATH={prefix}", "-DCMAKE_BUILD_TYPE=Release")
    run("cmake", "--build", tmp_path)
    out = run(tmp_path / "consumer")
    assert "double: 0 of 1000" in out and "float: 0 of 1000" in out
