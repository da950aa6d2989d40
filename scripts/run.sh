#!/usr/bin/env bash
# Set up (scripts/setup.sh) and start the tutor. Arguments go to `tutor`,
# and relative paths in them mean the folder you called this from.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/scripts/setup.sh"
exec "$repo/.venv/bin/tutor" "$@"
