"""Where a log file is written and how it reaches its path: a temporary file beside the target,
renamed into place when the log is finished, so that no reader sees half a file at the log's path
and two runs writing one path cannot interleave.

What happens to a file already at the path is the caller's choice (:data:`EXISTS`):

- ``replace``: the new log replaces it (``os.replace``);
- ``keep``: the existing file stays; the new log goes to the next numbered name beside it
  (``x.mcap`` -> ``x.1.mcap``, ``x.2.mcap``, ...);
- ``rotate``: the new log takes the path and the existing one moves to the next numbered name (the
  path always holds the newest log, the numbers count up with age: the highest is the newest of the
  earlier ones). ``flightsim run``'s default log path.

Renames that must not replace a file use ``renameat2(RENAME_NOREPLACE)`` where the kernel and file
system have it (Linux >= 3.15: ext4, xfs, btrfs, tmpfs), else ``link`` + ``unlink`` (also atomic
against an existing target), else a check followed by a rename (racy; file systems without hard
links). A target that is not a regular file (``/dev/null``, a FIFO) is written directly.
"""

from __future__ import annotations

import ctypes
import errno
import os
import re
import secrets
from pathlib import Path

#: The policies for a file already at the log's path (module docstring).
EXISTS = ("replace", "keep", "rotate")

_AT_FDCWD = -100
_RENAME_NOREPLACE = 1
_renameat2 = None
try:  # glibc >= 2.28
    _renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    _renameat2.argtypes = (ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint)
except (OSError, AttributeError):  # pragma: no cover - not glibc
    _renameat2 = None


def writes_directly(target: Path) -> bool:
    """Whether ``target`` is written in place: it exists and is not a regular file or directory (a
    device such as ``/dev/null`` or ``/dev/full``, a FIFO)."""
    try:
        st = target.stat()
    except OSError:
        return False
    import stat

    return not stat.S_ISREG(st.st_mode) and not stat.S_ISDIR(st.st_mode)


def open_temp(target: Path) -> tuple[Path, int]:
    """A new file beside ``target`` (hidden, ending ``.tmp``, named after the target and this process)
    opened for writing: its path and descriptor. Permissions as ``open(target, "wb")`` would give."""
    target.parent.mkdir(parents=True, exist_ok=True)
    if target.is_dir():
        raise IsADirectoryError(errno.EISDIR, "is a directory", str(target))
    while True:
        tmp = target.with_name(f".{target.name}.{os.getpid()}-{secrets.token_hex(4)}.tmp")
        try:
            return tmp, os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0), 0o666)
        except FileExistsError:  # pragma: no cover - a token drawn twice
            continue


def _rename_noreplace(src: Path, dst: Path) -> None:
    """Rename ``src`` to ``dst``; FileExistsError if ``dst`` exists (never replaces it)."""
    if _renameat2 is not None:
        if _renameat2(_AT_FDCWD, os.fsencode(src), _AT_FDCWD, os.fsencode(dst), _RENAME_NOREPLACE) == 0:
            return
        err = ctypes.get_errno()
        if err not in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP):  # not "unsupported here"
            raise OSError(err, os.strerror(err), str(src), None, str(dst))
    try:
        os.link(src, dst)
    except FileExistsError:
        raise
    except OSError as e:
        if e.errno not in (errno.EPERM, errno.ENOTSUP, errno.EOPNOTSUPP, errno.EMLINK):
            raise
        if dst.exists():  # no hard links on this file system: check, then rename (racy)
            raise FileExistsError(errno.EEXIST, "File exists", str(dst)) from None
        os.rename(src, dst)
        return
    os.unlink(src)


_NUMBERED = re.compile(r"\.(\d+)$")


def numbered(target: Path, n: int) -> Path:
    """The ``n``-th numbered name beside ``target``: ``x.mcap`` -> ``x.<n>.mcap``."""
    return target.with_name(f"{target.stem}.{n}{target.suffix}")


def next_number(target: Path) -> int:
    """One more than the highest number among ``target``'s numbered names (1 when there is none)."""
    top = 0
    try:
        names = os.listdir(target.parent)
    except OSError:
        names = []
    head, tail = target.stem + ".", target.suffix
    for name in names:
        if name.startswith(head) and name.endswith(tail):
            m = _NUMBERED.search(name[: len(name) - len(tail)] if tail else name)
            if m and name == numbered(target, int(m.group(1))).name:
                top = max(top, int(m.group(1)))
    return top + 1


def _to_numbered(src: Path, target: Path) -> Path:
    """Rename ``src`` to the next free numbered name of ``target``; returns that name."""
    while True:
        dst = numbered(target, next_number(target))
        try:
            _rename_noreplace(src, dst)
            return dst
        except FileExistsError:  # another run took that number at the same moment
            continue


def publish(tmp: Path, target: Path, exists: str) -> tuple[Path, Path | None]:
    """Move the finished file ``tmp`` to ``target`` under the policy ``exists`` (:data:`EXISTS`).
    Returns where the new file went and, with ``rotate``, where the earlier file at ``target`` went
    (None when there was none)."""
    if exists == "replace":
        os.replace(tmp, target)
        return target, None
    if exists == "keep":
        try:
            _rename_noreplace(tmp, target)
            return target, None
        except FileExistsError:
            return _to_numbered(tmp, target), None
    if exists != "rotate":
        raise ValueError(f"exists: expected one of {', '.join(EXISTS)}, got {exists!r}")
    moved: Path | None = None
    while True:
        try:
            _rename_noreplace(tmp, target)
            return target, moved
        except FileExistsError:
            pass
        try:
            moved = _to_numbered(target, target)
        except FileNotFoundError:  # another run moved it away first: try again
            continue
