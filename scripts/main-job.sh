#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build, and run the main job on its default.
# For now the main job is a drive demo on the ODE robot; it becomes "train the default agent on
# the ODE robot, then evaluate it" with the training loop.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
mkdir -p "$SERL_ROOT/runs"
"$SERL_BUILD/serl" drive --sim ode --twist 0.6,0.3,0.4 --seconds 5 --csv "$SERL_ROOT/runs/drive.csv"
