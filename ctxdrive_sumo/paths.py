"""Output paths checked before any work starts.

A command that writes files calls these on each of its output paths right after parsing, so
that a folder that cannot be created or written ends the command with one line naming the
path and the reason (a :class:`~ctxdrive_sumo.errors.UserError`, exit code 2) instead of a
traceback after minutes of driving. Writability is proved by creating and removing a temp
file, not guessed from permission bits: the bits say nothing for root, nor for read-only
or virtual file systems such as ``/proc``.
"""

from __future__ import annotations

import errno
import hashlib
import os
import tempfile
from pathlib import Path
from typing import BinaryIO, Callable

from ctxdrive_sumo.errors import UserError


def _reason(exc: OSError) -> str:
    return exc.strerror or str(exc)


def _missing(path: Path) -> list[Path]:
    """The folders ``mkdir(parents=True)`` would create for ``path``, deepest first."""
    missing = []
    while not path.exists() and path != path.parent:
        missing.append(path)
        path = path.parent
    return missing


def _dir_problem(path: Path, folder: str, keep: bool) -> str | None:
    """Create ``path`` (parents too) when missing and probe it; the problem found, or None.

    ``folder`` names the folder in the message ("the folder", "its folder X"). With ``keep``
    False the folders created for the probe are removed again, so a check that passes, or
    fails, leaves the file system as it was.
    """
    if path.exists() and not path.is_dir():
        return f"cannot use {folder}: it is a file, not a folder"
    created = _missing(path)
    try:
        try:
            path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            return f"cannot create {folder}: {_reason(exc)}"
        try:
            fd, probe = tempfile.mkstemp(prefix=".write-probe-", dir=path)
        except OSError as exc:
            return f"cannot write into {folder}: {_reason(exc)}"
        os.close(fd)
        try:
            os.unlink(probe)
        except OSError as exc:
            return f"cannot remove a file from {folder}: {_reason(exc)}"
        return None
    finally:
        if not keep:
            for made in created:
                try:
                    made.rmdir()
                except OSError:  # never made, or something else wrote into it meanwhile
                    pass


def writable_dir(path: Path, option: str = "--out", keep: bool = True) -> Path:
    """Create the folder ``path`` (parents too) if it is missing and prove it can be written into.

    Returns ``path``. Raises :class:`UserError` ``"{option} {path}: cannot ...: {reason}"`` when the
    folder cannot be created, is a file, or does not take a new file. With ``keep=False`` the
    folders made for the check are removed again (for a command that creates them itself once
    every other input has been checked, so that bad input leaves nothing behind).
    """
    path = Path(path)
    problem = _dir_problem(path, "the folder", keep)
    if problem:
        raise UserError(f"{option} {path}: {problem}")
    return path


def writable_file_parent(path: Path, option: str, keep: bool = True) -> Path:
    """Prove that the output file ``path`` can be written: its folder is created and probed as by
    :func:`writable_dir` (``keep`` as there), and ``path`` itself must not be a folder.

    Returns ``path``. Raises :class:`UserError` ``"{option} {path}: cannot ...: {reason}"``, naming
    the file (the folder's problem is the reason).
    """
    path = Path(path)
    if path.is_dir():
        raise UserError(f"{option} {path}: cannot write the file: it is a folder")
    problem = _dir_problem(path.parent, f"its folder {path.parent}", keep)
    if problem:
        raise UserError(f"{option} {path}: {problem}")
    return path


#: errno of a write that fails for want of room -> the reason :func:`atomic_write` gives
_NO_ROOM = {errno.ENOSPC: "no space left on the device", errno.EDQUOT: "disk quota exceeded",
            errno.EFBIG: "file too large (over the file-size limit of the process or the file system)"}


def _umask() -> int:
    """The process's umask, read without changing it (Linux's /proc; else set and restore)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except OSError:
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def atomic_write(path: Path, write: Callable[[BinaryIO], object]) -> Path:
    """Call ``write(file)`` on a temp file in ``path``'s folder, fsync it and ``os.replace`` it onto
    ``path``: a kill leaves the old file or the new one, never half a file.  The file gets the
    usual permissions (0666 less the umask), as ``open`` would make it.  Returns ``path``.

    A full disk, an exhausted quota or a file-size limit (ENOSPC, EDQUOT, EFBIG) raises
    :class:`UserError` ``"{path}: cannot write the file: {reason}"``; the temp file is removed
    and the old file at ``path``, if any, is left as it was."""
    path = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        try:
            os.fchmod(fd, 0o666 & ~_umask())  # mkstemp's 0600 would hide shared reports and datasets
            with os.fdopen(fd, "wb") as f:
                write(f)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
    except OSError as exc:
        if exc.errno in _NO_ROOM:
            raise UserError(f"{path}: cannot write the file: {_NO_ROOM[exc.errno]}") from None
        raise
    return path


def atomic_write_text(path: Path, text: str) -> Path:
    """Write ``text`` (UTF-8, newlines as given) to ``path`` atomically (:func:`atomic_write`)."""
    return atomic_write(path, lambda f: f.write(text.encode("utf-8")))


def file_sha256(path: Path) -> str:
    """The hex sha256 of a file's bytes, read in 1 MiB blocks."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()
