#!/usr/bin/env bash
# Set up (scripts/bootstrap.sh) and run the service with the default model and the embedded
# queue (no external server needed). Extra arguments go to `animeme serve`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
exec .venv/bin/animeme serve "$@"
