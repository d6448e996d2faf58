#!/usr/bin/env bash
# ctest python.install: installs the python component of the build into a temporary
# prefix and uses the package from there.
#   install_test.sh BUILD_DIR PYTHON PACKAGE_DIR_RELATIVE_TO_PREFIX [CONFIG]
set -euo pipefail
build=$1 python=$2 package_dir=$3 config=${4:-}
prefix=$(mktemp -d /tmp/gaitcycle-python-install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
args=(--install "$build" --prefix "$prefix" --component python)
[ -n "$config" ] && args+=(--config "$config")
cmake "${args[@]}" >/dev/null
test -f "$prefix/$package_dir/gaitcycle/__init__.py"
ls "$prefix/$package_dir"/gaitcycle/_gaitcycle*.so >/dev/null
cd "$prefix"
env -u PYTHONPATH PYTHONPATH="$prefix/$package_dir" PYTHONDONTWRITEBYTECODE=1 "$python" - "$prefix" <<'PY'
import sys
import gaitcycle as gc
prefix = sys.argv[1]
assert gc.__file__.startswith(prefix), gc.__file__
g = gc.find({"model": "simplest", "params": {"gamma": 0.009},
             "guess": {"state": [0.2, 0.4, -0.2, -0.015], "period": 3.9}}, solver="newton")
assert g.converged and g.stable and abs(g.fixed_point[0] - 0.20031090049483) < 1e-8, g
print("installed package works:", gc.__file__)
PY
