"""The module and the CLI compute with the same BLAS and LAPACK, whichever the machine selects.

Debian's libipopt.a and libblas.a are not position-independent, so the module links Ipopt
shared, and with it the machine's libblas.so.3 and liblapack.so.3 (the ones numpy loads
too); the CLI links Ipopt and MUMPS static but BLAS and LAPACK shared for that reason
(cmake/GaitcycleStaticSolvers.cmake). ctest runs this file with test_cli_equality.py with
both forced by LD_LIBRARY_PATH to OpenBLAS and to the reference BLAS;
GAITCYCLE_EXPECT_BLAS names the directory the BLAS must then come from.
"""

import os
import re
import subprocess

import numpy as np

import gaitcycle as gc
from conftest import CLI


def blas_dirs_mapped():
    """The directories of the BLAS libraries mapped into this process."""
    with open("/proc/self/maps") as maps:
        paths = {line.split()[-1] for line in maps if "/" in line}
    return {os.path.dirname(p) for p in paths if re.match(r"lib(open)?blas", os.path.basename(p))}


def cli_blas_dirs():
    """Where the dynamic loader finds the CLI's libblas.so.3 and liblapack.so.3 (this
    process's environment, LD_LIBRARY_PATH included)."""
    ldd = subprocess.run(["ldd", CLI], capture_output=True, text=True, check=True).stdout
    found = dict(re.findall(r"^\s*(lib(?:blas|lapack)\.so\.3) => (\S+)", ldd, re.M))
    assert set(found) == {"libblas.so.3", "liblapack.so.3"}, ldd
    return {name: os.path.dirname(os.path.realpath(path)) for name, path in found.items()}


def test_the_module_and_the_cli_load_the_blas_asked_for(simplest):
    # numpy's product of doubles and a solve of the module's, each through the loaded BLAS.
    a = np.arange(16.0).reshape(4, 4)
    assert np.array_equal(a @ np.eye(4), a)
    assert gc.find(simplest).stable
    mapped = blas_dirs_mapped()
    # One BLAS in the process: numpy's and Ipopt's (MUMPS's) are the same library.
    assert len(mapped) == 1, mapped
    cli = cli_blas_dirs()
    assert cli["libblas.so.3"] in mapped, (cli, mapped)
    expected = os.environ.get("GAITCYCLE_EXPECT_BLAS")
    if expected:
        directory = os.path.realpath(expected)
        assert os.path.isdir(directory), f"{expected} is missing (scripts/setup-deps installs it)"
        assert mapped == {directory}, (expected, mapped)
