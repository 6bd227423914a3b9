#!/usr/bin/env bash
# Fails when a C++ file differs from .clang-format (clang-format 14, Debian's clang-format-14),
# listing the files; `scripts/check_format.sh --fix` rewrites them instead.
set -euo pipefail
cd "$(dirname "$0")/.."
FORMAT=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z $FORMAT ]]; then
  echo "check_format: clang-format is not installed (apt-get install clang-format-14)" >&2
  exit 77
fi
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
else
  mapfile -t files < <(find app engine io viewer python bench tests -name '*.cpp' -o -name '*.h')
fi
if [[ ${1:-} == --fix ]]; then
  "$FORMAT" -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  "$FORMAT" --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  printf '%s\n' "${bad[@]}"
  echo "check_format: ${#bad[@]} file(s) differ from .clang-format (scripts/check_format.sh --fix)"
  exit 1
fi
echo "check_format: all ${#files[@]} C++ files follow .clang-format"
