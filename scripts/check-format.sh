#!/usr/bin/env bash
# Checks that every C++ file of the project is formatted as .clang-format says, with the
# clang-format Debian 12 ships (14): lists the files that are not and fails. To format them:
#   git ls-files '*.cpp' '*.h' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
format=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$format" ]; then
  echo "check-format: clang-format is not installed (scripts/install-deps.sh installs it)" >&2
  exit 1
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h')
bad=()
for f in "${files[@]}"; do
  if ! "$format" --dry-run --Werror "$f" > /dev/null 2>&1; then
    bad+=("$f")
  fi
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files are not formatted as .clang-format says:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "check-format: run: git ls-files '*.cpp' '*.h' | xargs $format -i" >&2
  exit 1
fi
echo "check-format: all ${#files[@]} C++ files formatted ($("$format" --version | head -1))" >&2
