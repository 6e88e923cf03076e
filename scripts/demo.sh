#!/usr/bin/env bash
# The main job on a built-in example: set everything up, then draw the
# Kegelring scenario and print its summary.
#
#   bash scripts/demo.sh [EXAMPLE] [OUTPUT.png]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
example=${1:-kegelring}
output=${2:-$example.png}
.venv/bin/terraclean render "$example" -o "$output"
