"""gaitcycle.__version__ and version_report(): the CLI's --version, for this process."""

import os

import gaitcycle as gc
from gaitcycle import _gaitcycle

from conftest import run_cli


def test_version_is_the_cli_s():
    cli = run_cli("--version").stdout.splitlines()
    ours = gc.version_report().splitlines()
    assert cli[0].startswith(f"gaitcycle {gc.__version__} (commit ")
    assert ours[0] == cli[0]  # the same version and commit
    assert [line.split(":")[0] for line in ours] == [line.split(":")[0] for line in cli]


def test_report_names_the_files_this_process_loaded():
    # The kernel's list of this process's mappings is the judge: a library either is a
    # file mapped here, or is linked statically into the extension module itself.
    with open("/proc/self/maps") as f:
        mapped = {line.split()[-1] for line in f if "/" in line}
    module = os.path.realpath(_gaitcycle.__file__)
    lines = gc.version_report().splitlines()[1:]
    assert [line.split(" ")[0].rstrip(":") for line in lines] == ["Ipopt", "MUMPS", "BLAS"]
    for line in lines:
        where = line.split(": ", 1)[1]
        if where.startswith("linked statically into "):
            assert where[len("linked statically into "):] == module, line
        else:
            assert where in mapped, line
