#!/usr/bin/env bash
# The house style is .clang-format: every C++ file of the project must already be formatted.
set -eu
src=$1
cd "$src"
fmt=$(command -v clang-format || command -v clang-format-14 || true)
if [ -z "$fmt" ]; then echo "clang-format not installed (scripts/install_deps.sh installs it)"; exit 1; fi
files=$(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find libsph apps benchmarks tests -name '*.[ch]pp')
"$fmt" --dry-run --Werror $files
echo "format: $(echo "$files" | wc -w) files clean"
