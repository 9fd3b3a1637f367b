#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the dry-bed dam break with its default
# config and compares the surge front with Martin & Moyce (1952) and Koshizuka & Oka (1996):
# a table on the terminal and out/dam_break/front.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
build/bin/sph_run configs/dam_break.toml --output out/dam_break --overwrite
/usr/bin/python3 scripts/plot_front.py out/dam_break --png out/dam_break/front.png
