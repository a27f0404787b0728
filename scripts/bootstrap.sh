#!/usr/bin/env bash
# Set up everything animeme needs on a fresh Debian machine: system packages (as root where
# missing), a virtual environment in .venv with the project and its extras, and the npm tools
# the tests use (Khronos glTF validator, the demo page's bundler and browser driver).
# Idempotent: a second run only checks.
set -euo pipefail
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1

APT_PACKAGES=(espeak-ng libespeak-ng1 chromium)
missing=()
for p in "${APT_PACKAGES[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" = 0 ]; then
        echo "bootstrap: installing Debian packages: ${missing[*]}"
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
    else
        echo "bootstrap: missing Debian packages (${missing[*]}); run as root or: sudo apt-get install ${missing[*]}" >&2
    fi
fi

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    "$PY" -m venv .venv
    .venv/bin/pip install -q --upgrade pip
fi
stamp=.venv/.animeme-installed
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ]; then
    .venv/bin/pip install -q -e ".[capture,test]"
    touch "$stamp"
fi
if [ -f package.json ] && command -v npm >/dev/null 2>&1; then
    if [ ! -d node_modules ] || [ package.json -nt node_modules ]; then
        npm ci --no-audit --no-fund --loglevel=error || npm install --no-audit --no-fund --loglevel=error
        touch node_modules
    fi
fi
