#!/usr/bin/env bash
# Builds BehaviorTree.CPP 4.10.0 from the vendored source and obtea's test driver into a cache
# outside the repository, once per machine (about 10 minutes on 2 cores). Safe to run again:
# every step is skipped when already done; the driver is rebuilt when its source changes.
#
# Usage: scripts/build-btcpp.sh [--library-only] [--print-prefix]
#
# Environment:
#   OBTEA_BTCPP_SRC    vendored source (default: ../shared/vendor/BehaviorTree.CPP-4.10.0,
#                      relative to the repository, or to the main checkout of a git worktree)
#   OBTEA_BTCPP_PREFIX install prefix (default: ${XDG_CACHE_HOME:-~/.cache}/obtea/btcpp-4.10.0)
#   OBTEA_BTCPP_JOBS   parallel compile jobs (default: the cores, nproc)
#
# Result (a stable interface; tests and benchmarks rely on it):
#   $PREFIX/lib/libbehaviortree_cpp.so, $PREFIX/include/behaviortree_cpp/...   the library
#   $PREFIX/bin/obtea-btcpp-driver                                            the driver
#   $PREFIX/.obtea-btcpp-built                                                 stamp: library ready
#
# The driver (source scripts/btcpp/obtea_btcpp_driver.cpp; its header comment is the full
# reference) loads a tree XML, registers the node types a world file lists as simulated
# multi-tick actions and conditions with string input ports, ticks the root with
# tickExactlyOnce() (never halting it) until SUCCESS, FAILURE or --max-ticks, and prints one
# JSON object on stdout:
#   obtea-btcpp-driver --world WORLD.json --tree TREE.xml [--max-ticks N] [--btlog OUT.btlog]
#   WORLD.json: {"nodes": [{"id", "kind", "ports"}], "conditions": {key: atom},
#     "actions": {key: {"name", "pre", "add", "del", "cost", "ticks"}}, "state": [atoms],
#     "goal": [[literals]], "failures": [{"action", "attempt", "at_tick", "permanent"}],
#     "random_failures": {"probability", "seed"}, "perturbations": [{"tick", "add", "del"}]}
#   result: {"status", "error", "ticks", "statuses", "goal_at_start", "started", "completed",
#     "failed", "halted", "refused", "spurious", "cost", "condition_ticks", "state",
#     "goal_reached"}
# From Python, obtea.bt.btcpp_driver writes the world of a task and runs it (run_driver).
set -euo pipefail
REPO=$(cd "$(dirname "$0")/.." && pwd)
VENDORED=shared/vendor/BehaviorTree.CPP-4.10.0
if [ -z "${OBTEA_BTCPP_SRC:-}" ]; then
  # A git worktree lives elsewhere: fall back to the main checkout's sibling directory.
  SRC=$REPO/../$VENDORED
  if [ ! -d "$SRC" ] && common=$(git -C "$REPO" rev-parse --path-format=absolute --git-common-dir 2>/dev/null); then
    SRC=$(dirname "$common")/../$VENDORED
  fi
else
  SRC=$OBTEA_BTCPP_SRC
fi
PREFIX=${OBTEA_BTCPP_PREFIX:-${XDG_CACHE_HOME:-$HOME/.cache}/obtea/btcpp-4.10.0}
JOBS=${OBTEA_BTCPP_JOBS:-$(nproc 2>/dev/null || echo 1)}
DRIVER_SRC=$REPO/scripts/btcpp/obtea_btcpp_driver.cpp
say() { printf '[build-btcpp] %s\n' "$*" >&2; }

library_only=0
for arg in "$@"; do
  case $arg in
    --library-only) library_only=1 ;;
    --print-prefix) echo "$PREFIX"; exit 0 ;;
    *) say "unknown option: $arg"; exit 2 ;;
  esac
done

if [ ! -f "$PREFIX/.obtea-btcpp-built" ]; then
  if [ ! -f "$SRC/CMakeLists.txt" ]; then
    say "BehaviorTree.CPP source not found at $SRC (set OBTEA_BTCPP_SRC)"
    exit 1
  fi
  for tool in cmake c++; do
    command -v "$tool" >/dev/null 2>&1 || { say "$tool is required"; exit 1; }
  done
  # The source tree may be read-only, and CMake writes into it (.clangd): build from a copy.
  say "copying source into $PREFIX/src"
  rm -rf "$PREFIX/src" "$PREFIX/build"
  mkdir -p "$PREFIX"
  cp -R "$SRC" "$PREFIX/src"
  chmod -R u+w "$PREFIX/src"
  say "configuring (library only: no tests, examples, tools, ZeroMQ or SQLite)"
  cmake -S "$PREFIX/src" -B "$PREFIX/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$PREFIX" -DCMAKE_INSTALL_LIBDIR=lib \
    -DBTCPP_SHARED_LIBS=ON -DBTCPP_BUILD_TOOLS=OFF -DBTCPP_EXAMPLES=OFF -DBUILD_TESTING=OFF \
    -DBTCPP_GROOT_INTERFACE=OFF -DBTCPP_SQLITE_LOGGING=OFF >/dev/null
  say "compiling with $JOBS job(s) (about 10 minutes on 2 cores)"
  cmake --build "$PREFIX/build" -j "$JOBS"
  cmake --install "$PREFIX/build" >/dev/null
  touch "$PREFIX/.obtea-btcpp-built"
  say "library installed in $PREFIX"
fi

[ "$library_only" = 1 ] && exit 0

DRIVER=$PREFIX/bin/obtea-btcpp-driver
if [ ! -x "$DRIVER" ] || [ "$DRIVER_SRC" -nt "$DRIVER" ]; then
  say "compiling the driver"
  mkdir -p "$PREFIX/bin"
  c++ -std=c++17 -O2 -Wall -Wextra -Werror -I"$PREFIX/include" "$DRIVER_SRC" \
    -L"$PREFIX/lib" -Wl,-rpath,"$PREFIX/lib" -lbehaviortree_cpp -o "$DRIVER.tmp"
  mv "$DRIVER.tmp" "$DRIVER"
fi
say "ready: $DRIVER"
