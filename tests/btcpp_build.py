"""The BehaviorTree.CPP 4.10 build of ``scripts/build-btcpp.sh``, for the tests that need it:
where it is, a skip marker when it is absent, and compiling a program against it."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from obtea.bt.btcpp_driver import btcpp_prefix, driver_path

PREFIX = btcpp_prefix()
BUILT = (PREFIX / ".obtea-btcpp-built").exists() and driver_path() is not None

#: Skips a test when the library or the driver has not been built.
requires_btcpp = pytest.mark.skipif(
    not BUILT, reason=f"BehaviorTree.CPP 4.10 is not built in {PREFIX}: run scripts/build-btcpp.sh")


def compile_against_btcpp(source: Path, binary: Path, *include_dirs: Path) -> None:
    """Compile one C++ file with ``-Wall -Wextra -Werror`` against the built library."""
    command = ["c++", "-std=c++17", "-Wall", "-Wextra", "-Werror", f"-I{PREFIX / 'include'}",
               *(f"-I{d}" for d in include_dirs), str(source), f"-L{PREFIX / 'lib'}",
               f"-Wl,-rpath,{PREFIX / 'lib'}", "-lbehaviortree_cpp", "-o", str(binary)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
