#!/usr/bin/env bash
# The code checks CI runs: every C++ file as .clang-format says (clang-format --dry-run
# -Werror), and the Qt-free code (core/, calibration/, app/cli/) clean under .clang-tidy
# (bugprone, performance, a few readability checks, all as errors), and every project include
# within the including target's links (scripts/check-links.py).
#   scripts/lint.sh [BUILD_DIR]      (a configured build: its compile_commands.json)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
jobs="$(nproc)"
for tool in clang-format clang-tidy; do
  command -v "$tool" >/dev/null || { echo "lint: $tool not installed (scripts/install-deps.sh)" >&2; exit 2; }
done

mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.cc')
echo "lint: clang-format on ${#files[@]} files" >&2
clang-format --dry-run -Werror "${files[@]}"

if [ ! -f "$build/compile_commands.json" ]; then
  echo "lint: $build/compile_commands.json missing; configure first (make configure)" >&2
  exit 2
fi
echo "lint: includes against links (scripts/check-links.py)" >&2
python3 scripts/check-links.py "$build/lintel-targets.json"

mapfile -t sources < <(git ls-files 'core/*.cpp' 'calibration/*.cpp' 'app/cli/*.cpp')
echo "lint: clang-tidy on ${#sources[@]} files, $jobs at a time" >&2
log="$build/clang-tidy.log"
printf '%s\n' "${sources[@]}" |
  xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet >"$log" 2>/dev/null || true
if grep -E "(warning|error):" "$log"; then
  echo "lint: clang-tidy found the above (full output in $log)" >&2
  exit 1
fi
echo "lint: clean" >&2
