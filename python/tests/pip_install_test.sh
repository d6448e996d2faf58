#!/usr/bin/env bash
# ctest python.pip_install: `pip install .` of the source tree into a new virtual
# environment, offline (--no-index, --no-build-isolation: the build backend and numpy are
# Debian's, seen through --system-site-packages), then the package imported from there and
# compared with the CLI. Skipped (exit 77) only if a Debian package it needs is missing.
#   pip_install_test.sh SOURCE_DIR PYTHON CMAKE_BUILD_DIR CLI
set -euo pipefail
source_dir=$1 python=$2 cmake_build=$3 cli=$4

missing=()
for need in "ensurepip python3-venv" "pip python3-pip" "setuptools python3-setuptools" \
            "wheel python3-wheel" "numpy python3-numpy"; do
  "$python" -c "import ${need% *}" 2>/dev/null || missing+=("${need#* }")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "SKIP: $python lacks ${missing[*]} (scripts/setup-deps installs them)"
  exit 77
fi

work=$(mktemp -d /tmp/gaitcycle-pip.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$python" -m venv --system-site-packages "$work/venv"
# setuptools' own build folders go to the temporary folder, not into the source tree.
mkdir "$work/egg"
printf '[build]\nbuild_base = %s\n[egg_info]\negg_base = %s\n' "$work/build" "$work/egg" >"$work/extra.cfg"
DIST_EXTRA_CONFIG="$work/extra.cfg" GAITCYCLE_CMAKE_BUILD_DIR="$cmake_build" \
  "$work/venv/bin/python" -m pip install --no-index --no-build-isolation --no-cache-dir \
  --quiet "$source_dir"

cd "$work"
version=$("$cli" --version)
env -u PYTHONPATH PYTHONDONTWRITEBYTECODE=1 "$work/venv/bin/python" - "$work/venv" "$version" <<'PY'
import importlib.metadata, os, sys
venv, cli_version = sys.argv[1], sys.argv[2].splitlines()[0]
import gaitcycle as gc
assert os.path.realpath(gc.__file__).startswith(os.path.realpath(venv)), gc.__file__
assert importlib.metadata.version("gaitcycle") == gc.__version__  # what pip recorded
# The version; not the commit, which each build took when it was configured.
ours = gc.version_report().splitlines()[0]
assert ours.split(" (commit ")[0] == cli_version.split(" (commit ")[0], (ours, cli_version)
assert ours.startswith(f"gaitcycle {gc.__version__} (commit "), ours
g = gc.find({"model": "simplest", "params": {"gamma": 0.009},
             "guess": {"state": [0.2, 0.4, -0.2, -0.015], "period": 3.9}}, solver="newton")
# The simplest walker's long gait at slope 0.009 (Garcia et al. 1998; tests/test_table_one.cpp).
assert g.converged and g.stable and abs(g.fixed_point[0] - 0.20031090049483) < 1e-8, g
print("pip-installed package works:", gc.__file__)
print(gc.version_report(), end="")
PY
