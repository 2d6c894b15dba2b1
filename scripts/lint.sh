#!/bin/sh
# make lint: catkin_lint over every package (-W2: an error or warning fails), the C++ against the root's
# .clang-format, the Python through black (pyproject.toml) and flake8 (.flake8). Every check runs and
# each failure is listed; the exit status is non-zero if any failed.
# Usage: scripts/lint.sh [--fix]   (--fix rewrites the C++ and Python in place first)
set -u
cd "$(dirname "$0")/.."
mkdir -p build
status=0

cpp=$(git ls-files '*.cc' '*.h' '*.cpp' '*.hpp')
# The Python: *.py and the scripts whose first line runs python3.
py=$( (git ls-files '*.py'
       git ls-files | grep -v '\.py$' | while read -r f; do
         [ -f "$f" ] && head -n 1 "$f" | grep -q '^#!.*python3' && echo "$f"
       done) | sort -u)

if [ "${1:-}" = "--fix" ]; then
  clang-format -i $cpp
  black -q $py
fi

for tool in catkin_lint clang-format black flake8; do
  command -v $tool > /dev/null || { echo "lint: $tool is not installed (make setup)" >&2; exit 1; }
done
echo "lint: $(clang-format --version | head -n 1); black $(black --version | head -n 1 | awk '{print $2}'); flake8 $(flake8 --version | awk '{print $1}')"

catkin_lint -W2 src 2>&1 | grep -v rosdep > build/catkin_lint.txt
cat build/catkin_lint.txt
if grep -qE ': (error|warning):' build/catkin_lint.txt; then
  echo "lint: catkin_lint found errors or warnings" >&2; status=1
fi

bad=""
for f in $cpp; do
  clang-format --dry-run --Werror "$f" > /dev/null 2>&1 || bad="$bad $f"
done
if [ -n "$bad" ]; then
  echo "lint: not as .clang-format lays them out (scripts/lint.sh --fix):$bad" >&2; status=1
fi

if ! black --check $py 2> build/black.txt; then
  grep '^would reformat' build/black.txt >&2
  echo "lint: black would reformat the files above (scripts/lint.sh --fix)" >&2; status=1
fi
if ! flake8 $py; then
  echo "lint: flake8 found the problems above" >&2; status=1
fi

[ $status -eq 0 ] && echo "lint: catkin_lint, clang-format ($(echo $cpp | wc -w) files), black and flake8 ($(echo $py | wc -w) files) clean"
exit $status
