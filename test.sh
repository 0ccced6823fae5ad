#!/usr/bin/env bash
# Installs what is missing (./install.sh), builds BehaviorTree.CPP 4.10 for its tests
# (scripts/build-btcpp.sh), then runs the whole test suite, slow tests included.
set -euo pipefail
cd "$(dirname "$0")"
./install.sh

# BehaviorTree.CPP 4.10 for the conformance and node-library tests (which skip without it):
# built once into ~/.cache/obtea/btcpp-4.10.0, about 10 minutes on 2 cores; OBTEA_SKIP_BTCPP=1
# skips it. cmake and a C++ compiler are installed with apt-get when missing and possible.
if [ "${OBTEA_SKIP_BTCPP:-0}" != 1 ]; then
  if ! command -v cmake >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    echo "[test] installing cmake and g++ with apt-get (BehaviorTree.CPP build)" >&2
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq cmake g++ >/dev/null; } \
      || echo "[test] warning: cmake could not be installed" >&2
  fi
  nice -n 10 scripts/build-btcpp.sh \
    || echo "[test] warning: BehaviorTree.CPP 4.10 was not built; its tests will be skipped" >&2
fi

exec .venv/bin/python -m pytest "$@"
