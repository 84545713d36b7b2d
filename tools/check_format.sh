#!/usr/bin/env bash
# Fails (and lists the files) if any C++ source differs from .clang-format; `--fix` rewrites them.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
command -v clang-format >/dev/null || { echo "check_format.sh: clang-format is not installed (tools/setup.sh installs it)" >&2; exit 2; }
mapfile -t files < <(find components tools tests bringup -name '*.cpp' -o -name '*.hpp' | sort)
if [[ "${1:-}" == "--fix" ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "not formatted (run tools/check_format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "${#files[@]} files formatted"
