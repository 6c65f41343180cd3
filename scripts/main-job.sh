#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build, then the main job on its defaults:
# train the default agent ("ours": TD3 + Difficulty Manager + Episodic Noise) on the ODE robot,
# evaluate it on data/goals/test200.csv, print the success rate and write the figures.
# Run again, it resumes (or, when finished, re-tests) runs/ours instead of starting over.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
run="$SERL_ROOT/runs/ours"
mkdir -p "$SERL_ROOT/runs"
"$SERL_BUILD/serl" train --preset ours --sim ode --out "$run" --resume
"$SERL_BUILD/serl" eval --policy "$run/best.model" --out "$run/eval"
"$SERL_BUILD/serl" plot "$run"
