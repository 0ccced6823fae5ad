"""Output files and symbolic links: no write through a link to nothing, no folders created
where a link points (docs/ERRORS.md)."""

from __future__ import annotations

from pathlib import Path

import pytest

from obtea.bench.runner import ResultsLog
from obtea.cli.main import main
from obtea.errors import ObteaError
from obtea.fileio import atomic_write_text

ROOT = Path(__file__).resolve().parent.parent
COFFEE = str(ROOT / "examples" / "coffee.json")


@pytest.mark.parametrize("option", ["--plan-out", "--out"])
def test_a_dangling_link_is_refused_and_its_folders_are_not_created(capsys, tmp_path, option) -> None:
    missing = tmp_path / "nonexistent" / "dir" / "plan.txt"
    link = tmp_path / "x.txt"
    link.symlink_to(missing)
    code = main(["plan", "--problem", COFFEE, option, str(link)])
    err = capsys.readouterr().err
    assert code == 1 and "symbolic link" in err and "does not exist" in err
    assert not (tmp_path / "nonexistent").exists() and link.is_symlink()


def test_a_path_through_a_dangling_folder_link_creates_nothing(tmp_path) -> None:
    (tmp_path / "out").symlink_to(tmp_path / "gone" / "folder")
    with pytest.raises(ObteaError, match="cannot write the file"):
        atomic_write_text(tmp_path / "out" / "sub" / "tree.txt", "x")
    assert not (tmp_path / "gone").exists()


def test_a_link_to_an_existing_file_is_written_through(tmp_path) -> None:
    target = tmp_path / "real.txt"
    target.write_text("old")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    atomic_write_text(link, "new")
    assert link.is_symlink() and target.read_text() == "new"


def test_missing_folders_of_a_plain_path_are_still_created(tmp_path) -> None:
    atomic_write_text(tmp_path / "a" / "b" / "tree.txt", "x")
    assert (tmp_path / "a" / "b" / "tree.txt").read_text() == "x"


def test_a_results_file_behind_a_dangling_link_is_refused(tmp_path) -> None:
    link = tmp_path / "results.jsonl"
    link.symlink_to(tmp_path / "elsewhere" / "results.jsonl")
    with pytest.raises(ObteaError, match="symbolic link"):
        ResultsLog(link).append([{"job": ["x"], "value": 1}])
    assert not (tmp_path / "elsewhere").exists()
