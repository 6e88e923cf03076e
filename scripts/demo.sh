#!/usr/bin/env bash
# The main job on a built-in example: set everything up, then simulate the
# Kegelring scenario with the closed-loop executive (the paper's Algorithm 3,
# C++ motion control, Box2D physics), print the summary and draw the final
# state with the robot's trajectory into a PNG.
#
#   bash scripts/demo.sh [EXAMPLE] [OUTPUT.png]
#
# The exit status is terraclean simulate's: 0 cleared, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --core
example=${1:-kegelring}
output=${2:-$example-run.png}
.venv/bin/terraclean simulate "$example" --image "$output"
