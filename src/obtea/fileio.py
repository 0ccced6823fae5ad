"""Reading input files with one-line errors, and writing output files safely.

Reading: :func:`read_text_file` and :func:`parse_json` turn every way a file can be unreadable
(missing, a directory, not UTF-8, JSON that is broken, nested too deeply or holds a number
with too many digits) into the caller's error class with the file, line and column.

Writing: :func:`atomic_write_bytes` writes a temporary file beside the target and renames it
into place, so an interrupted run never leaves a half-written output. It keeps the mode of an
existing file, writes through symbolic links (the link stays, its target is replaced), writes
in place to a file with several hard links (so the links stay one file), writes directly to
special files such as ``/dev/stdout``, and turns every failure into an :class:`ObteaError`
naming the path, leaving no temporary file behind. Missing parent folders are created, except
on the way of a symbolic link: a link to a missing file is refused (writing there would put a
file, and folders, wherever the link points), and so is an empty path.
:func:`prepare_append` does the same checks for files that grow line by line.
"""

from __future__ import annotations

import codecs
import json
import os
import stat
import tempfile
from pathlib import Path
from typing import Any

from .errors import ObteaError, abbreviate


def read_text_file(path: str | Path, what: str, error: type[ObteaError] = ObteaError) -> str:
    """The UTF-8 text of ``path``; ``what`` names the file in messages ("the problem file")."""
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise error(f"{path}: cannot read {what} ({err.strerror or err})") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = data.count(b"\n", 0, err.start) + 1
        column = err.start - (data.rfind(b"\n", 0, err.start) + 1) + 1
        hint = "; it looks like UTF-16, save it as UTF-8" if data.startswith(
            (codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)) else ""
        raise error(
            f"{path}:{line}:{column}: {what} is not UTF-8 text "
            f"(byte 0x{data[err.start]:02x}){hint}"
        ) from None


def parse_json(text: str, source: str, error: type[ObteaError] = ObteaError) -> Any:
    """Decode JSON text; every failure is ``error`` naming ``source``, line and column."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as err:
        raise error(f"{source}:{err.lineno}:{err.colno}: invalid JSON: {err.msg}") from None
    except RecursionError:
        raise error(f"{source}: the JSON is nested too deeply to read") from None
    except ValueError as err:  # e.g. an integer of more than 4300 digits
        raise error(f"{source}: invalid JSON: {abbreviate(str(err), 120)}") from None


#: Where paths name devices and streams, written directly (never replaced).
_SPECIAL_DIRS = ("/dev/", "/proc/")


def check_output_path(path: str | Path) -> Path:
    """The file that writing ``path`` would create or replace (symbolic links followed);
    creates its missing parent folders unless a link leads there. Raises :class:`ObteaError`
    for an empty path and a link to a missing file."""
    if str(path) == "":
        raise ObteaError("cannot write a file with an empty name")
    target = Path(os.path.realpath(path))
    if os.path.lexists(path) and not target.exists():
        raise ObteaError(f"{abbreviate(str(path), 120)}: cannot write the file: it is a symbolic link "
                         f"to {abbreviate(str(target), 120)}, which does not exist")
    if not target.parent.exists() and Path(os.path.abspath(path)).parent == target.parent:
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise _write_error(path, err) from None
    return target


def prepare_append(path: str | Path) -> Path:
    """``path`` checked and its folder created as :func:`atomic_write_bytes` would, before
    appending to it."""
    check_output_path(path)
    return Path(path)


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` (see the module text for what happens around it)."""
    if str(path).startswith(_SPECIAL_DIRS):  # /dev/stdout: its link target is no path to write to
        target = Path(path)
    else:
        target = check_output_path(path)  # through symbolic links: the link stays a link
    try:
        info = os.stat(target)
    except FileNotFoundError:
        info = None
    except OSError as err:
        raise _write_error(path, err) from None
    if info is not None and stat.S_ISDIR(info.st_mode):
        raise ObteaError(f"{path}: cannot write the file: it is a directory")
    try:
        if (info is not None and not stat.S_ISREG(info.st_mode)) or str(path).startswith(_SPECIAL_DIRS):
            _write_directly(target, data, os.O_WRONLY | os.O_APPEND)  # /dev/stdout, a pipe, a tty
        elif info is not None and info.st_nlink > 1:
            _write_directly(target, data, os.O_WRONLY | os.O_TRUNC)  # keep the hard links
        else:
            _write_replacing(target, data, None if info is None else stat.S_IMODE(info.st_mode))
    except OSError as err:
        raise _write_error(path, err) from None


def _write_directly(target: Path, data: bytes, flags: int) -> None:
    fd = os.open(target, flags)
    try:
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view):]
    finally:
        os.close(fd)


def _write_replacing(target: Path, data: bytes, mode: int | None) -> None:
    """Temporary file beside ``target`` (a short name, whatever the target's), then rename."""
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=".obtea-", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.chmod(tmp, mode if mode is not None else 0o666 & ~_umask())  # mkstemp makes 0600
        os.replace(tmp, target)
    except BaseException:  # also KeyboardInterrupt and the SystemExit of SIGTERM (cli.main)
        Path(tmp).unlink(missing_ok=True)
        raise


def _write_error(path: str | Path, err: OSError) -> ObteaError:
    reason = err.strerror or str(err)
    if isinstance(err, (FileExistsError, NotADirectoryError)):
        reason = "a parent of it is not a directory"
    return ObteaError(f"{abbreviate(str(path), 120)}: cannot write the file ({reason})")


def atomic_write_text(path: str | Path, text: str) -> None:
    """Atomic text write in UTF-8."""
    atomic_write_bytes(path, text.encode("utf-8"))


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current
