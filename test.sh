#!/usr/bin/env bash
# Installs what is missing (./install.sh), then runs the whole test suite, slow tests included.
set -euo pipefail
cd "$(dirname "$0")"
./install.sh
exec .venv/bin/python -m pytest "$@"
