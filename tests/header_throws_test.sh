#!/usr/bin/env bash
# Every public header that mentions a gaitcycle error type (InvalidInput) includes
# errors.hpp itself, so that a caller can catch what it documents without guessing.
set -euo pipefail
dir="$1"
status=0
while IFS= read -r header; do
  [ "$(basename "$header")" = errors.hpp ] && continue
  if ! grep -q '#include "gaitcycle/errors.hpp"' "$header"; then
    echo "${header#"$dir"/}: mentions InvalidInput but does not include gaitcycle/errors.hpp"
    status=1
  fi
done < <(grep -rl 'InvalidInput' "$dir")
exit $status
