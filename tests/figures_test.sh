#!/usr/bin/env bash
# The README's pictures regenerate byte for byte: scripts/figures draws them afresh into a
# temporary folder with the gaitcycle under test, and each must equal its docs/ copy.
#   figures_test.sh SOURCE_DIR GAITCYCLE
set -euo pipefail
source_dir=$1 gaitcycle=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
GAITCYCLE=$gaitcycle "$source_dir/scripts/figures" "$tmp/out" "$tmp/work" >/dev/null
status=0
for committed in "$source_dir"/docs/*.png; do
  name=$(basename "$committed")
  if [ ! -f "$tmp/out/$name" ]; then
    echo "figures: docs/$name is not drawn by scripts/figures"
    status=1
  elif ! cmp -s "$committed" "$tmp/out/$name"; then
    echo "figures: docs/$name differs from what scripts/figures draws now (run scripts/figures)"
    status=1
  fi
done
for drawn in "$tmp/out"/*.png; do
  [ -f "$source_dir/docs/$(basename "$drawn")" ] || { echo "figures: $(basename "$drawn") is drawn but not in docs/"; status=1; }
done
[ "$status" -eq 0 ] && echo "figures: $(ls "$tmp/out" | wc -l) pictures, each equal to docs/"
exit $status
