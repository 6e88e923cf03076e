#!/usr/bin/env bash
# The main job on a built-in example: set everything up, then plan the
# Kegelring scenario with the paper's Algorithm 3, print the pushes and draw
# the plan (corridors, start places, paths) into a PNG.
#
#   bash scripts/demo.sh [EXAMPLE] [OUTPUT.png]
#
# The exit status is terraclean plan's: 0 cleared, 1 impossible.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
example=${1:-kegelring}
output=${2:-$example-plan.png}
.venv/bin/terraclean plan "$example" --image "$output"
