#!/usr/bin/env bash
# Set up (scripts/setup.sh) and start the tutor. Arguments go to `tutor`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/tutor "$@"
