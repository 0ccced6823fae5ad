"""Atomic writes leave either the old file or the new one, with the usual permissions."""

import os

import pytest

from obtea.fileio import atomic_write_bytes, atomic_write_text


def test_atomic_write_replaces_the_file_and_respects_the_umask(tmp_path) -> None:
    target = tmp_path / "out" / "tree.txt"
    atomic_write_text(target, "one")
    atomic_write_text(target, "two")
    assert target.read_text() == "two"
    umask = os.umask(0)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask
    assert [p.name for p in target.parent.iterdir()] == ["tree.txt"]


def test_a_failed_write_leaves_no_temporary_file(tmp_path) -> None:
    target = tmp_path / "tree.txt"
    with pytest.raises(TypeError):
        atomic_write_bytes(target, 123)  # type: ignore[arg-type]  # fails inside the write
    assert list(tmp_path.iterdir()) == []
