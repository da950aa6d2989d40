#!/usr/bin/env bash
# Set up (scripts/setup.sh) and run the test suite: with no arguments the whole
# suite (what CI runs); otherwise the arguments go to pytest, and relative
# paths in them mean the folder you called this from
# (e.g. `bash scripts/test.sh tests/test_cli.py -x`).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/scripts/setup.sh"
if (($# == 0)); then
    cd "$repo"
    exec .venv/bin/python -m pytest
fi
exec "$repo/.venv/bin/python" -m pytest --rootdir="$repo" -c "$repo/pyproject.toml" "$@"
