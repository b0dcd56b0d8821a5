#!/bin/sh
# Checks that every C++ source of the project is formatted as .clang-format says.
#
#   format_check.sh SOURCE_DIR CLANG_FORMAT
#
# Looks at *.h and *.cpp under app/, core/, render/ and tests/ of SOURCE_DIR. Prints each file
# that differs (with clang-format's own diagnostics) and exits 1; exits 2 with one line when
# CLANG_FORMAT cannot be run or no source is found, so a broken check never passes.
set -u
src=${1:?usage: format_check.sh SOURCE_DIR CLANG_FORMAT}
tool=${2:?usage: format_check.sh SOURCE_DIR CLANG_FORMAT}

if ! "$tool" --version >/dev/null 2>&1; then
  echo "format check: cannot run '$tool' (install the clang-format package: ./setup.sh deps)"
  exit 2
fi
files=$(cd "$src" && find app core render tests -type f \( -name '*.h' -o -name '*.cpp' \) | sort)
if [ -z "$files" ]; then
  echo "format check: no C++ sources under $src/{app,core,render,tests}"
  exit 2
fi

count=$(echo "$files" | wc -l)
# One run over all files; only when it fails, one run a file to name them.
# shellcheck disable=SC2086
if (cd "$src" && "$tool" --dry-run -Werror --style=file $files >/dev/null 2>&1); then
  echo "format check: $count files match .clang-format"
  exit 0
fi
bad=""
for f in $files; do
  if ! (cd "$src" && "$tool" --dry-run -Werror --style=file "$f" >/dev/null 2>&1); then
    bad="$bad $f"
  fi
done
if [ -n "$bad" ]; then
  for f in $bad; do
    echo "not formatted: $f"
  done
  echo "format check: fix with: clang-format -i --style=file$bad"
  exit 1
fi
echo "format check: clang-format failed on the whole set but on no single file"
exit 2
