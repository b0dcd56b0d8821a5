#!/bin/sh
# Runs clang-tidy (the checks in .clang-tidy) on the sources listed in tests/style/tidy_files.txt,
# the files known to be clean; a file joins the list once clang-tidy finds nothing in it.
#
#   tidy_check.sh SOURCE_DIR BUILD_DIR CLANG_TIDY
#
# BUILD_DIR holds compile_commands.json. Prints each file with findings and exits 1; exits 2
# with one line when CLANG_TIDY cannot be run or the list is empty, so a broken check never
# passes.
set -u
src=${1:?usage: tidy_check.sh SOURCE_DIR BUILD_DIR CLANG_TIDY}
build=${2:?usage: tidy_check.sh SOURCE_DIR BUILD_DIR CLANG_TIDY}
tool=${3:?usage: tidy_check.sh SOURCE_DIR BUILD_DIR CLANG_TIDY}

if ! "$tool" --version >/dev/null 2>&1; then
  echo "tidy check: cannot run '$tool' (install the clang-tidy package: ./setup.sh deps)"
  exit 2
fi
if [ ! -f "$build/compile_commands.json" ]; then
  echo "tidy check: no compile_commands.json in $build"
  exit 2
fi
files=$(grep -v '^#' "$src/tests/style/tidy_files.txt" | grep .)
[ -n "$files" ] || { echo "tidy check: tests/style/tidy_files.txt lists no file"; exit 2; }
bad=""
count=0
for f in $files; do
  count=$((count + 1))
  if ! (cd "$src" && "$tool" -p "$build" --quiet "$f" >/tmp/tidy.$$ 2>&1); then
    grep -E 'error:|warning:' /tmp/tidy.$$ | head -5
    bad="$bad $f"
  fi
done
rm -f /tmp/tidy.$$
if [ -n "$bad" ]; then
  echo "tidy check: findings in$bad"
  exit 1
fi
echo "tidy check: $count files clean"
