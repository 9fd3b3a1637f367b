#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit, validation, CLI,
# installed-package consumer). This is the command README and CI give.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900
