#!/usr/bin/env bash
# Installs what is missing (./install.sh), then runs obtea: an instruction in, a behavior tree out.
#   ./obtea.sh "Bring me a coffee at table one"         (the café domain, embedded model, offline)
#   ./obtea.sh plan --problem examples/coffee.json    (any subcommand)
set -euo pipefail
cd "$(dirname "$0")"
./install.sh
exec .venv/bin/obtea "$@"
