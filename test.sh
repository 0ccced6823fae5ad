#!/usr/bin/env bash
# Installs what is missing (./install.sh), runs the linter (ruff, configured in pyproject.toml),
# then the whole test suite, slow tests included.
set -euo pipefail
cd "$(dirname "$0")"
./install.sh
.venv/bin/python -m ruff check .
exec .venv/bin/python -m pytest "$@"
