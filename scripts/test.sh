#!/usr/bin/env bash
# Set up (scripts/setup.sh) and run the test suite: with no arguments the whole
# suite (what CI runs); arguments go to pytest (e.g. `bash scripts/test.sh
# tests/test_cli.py -x`), and a path among them (or a path::test id) means the
# folder you called this from; pytest itself runs in the repository.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
args=()
for arg in "$@"; do
    path="${arg%%::*}"
    if [[ "$arg" != -* && -e "$path" ]]; then
        arg="$(cd "$(dirname "$path")" && pwd)/$(basename "$path")${arg:${#path}}"
    fi
    args+=("$arg")
done
cd "$repo"
bash scripts/setup.sh
exec .venv/bin/python -m pytest ${args[@]+"${args[@]}"}
