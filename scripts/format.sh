#!/usr/bin/env bash
# Formats the C++ sources with clang-format 14 and the project's .clang-format:
#   bash scripts/format.sh            reformats every tracked .cpp and .hpp in place
#   bash scripts/format.sh --check    changes nothing; lists the files that differ from the
#                                     format, shows the first difference, and fails (status 1)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
format=clang-format-14
if ! command -v "$format" >/dev/null; then
  echo "format.sh: $format is missing (bash scripts/setup.sh installs it)" >&2
  exit 1
fi
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
else
  mapfile -t files < <(find include src tests -name '*.cpp' -o -name '*.hpp' | sort)
fi
if [ "${1:-}" != "--check" ]; then
  "$format" -i "${files[@]}"
  exit 0
fi
# One process for the whole tree; only when it finds something, file by file to name them.
"$format" --dry-run --Werror "${files[@]}" >/dev/null 2>&1 && exit 0
bad=()
for f in "${files[@]}"; do
  "$format" "$f" | cmp -s - "$f" || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "format.sh: ${#bad[@]} file(s) differ from .clang-format (bash scripts/format.sh fixes them):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "the first difference, in ${bad[0]}:" >&2
  diff -u "${bad[0]}" <("$format" "${bad[0]}") | head -n 30 >&2 || true
  exit 1
fi
# The whole-tree run failed, yet every file alone is formatted: say what clang-format said.
"$format" --dry-run --Werror "${files[@]}" 2>&1 | head -n 20 >&2
exit 1
