"""Results for a general layout computed once per build and shared between processes.

Several exact results hold for every layout and take the same seconds in every process that needs
them (the general factorization of det A, the DKM layout theorem, the lemmas behind the aspects,
the derivations of :mod:`ppps.laws`, the group action of :mod:`ppps.mechanism`).  The book runs
each page in its own kernel, so each would compute them again.  :func:`shared_result` keeps such a
result for the process (like ``functools.lru_cache``) and, when the environment variable
``PPPS_SHARED_RESULTS`` names a folder, also as a pickle there, under a key made of the function's
name, every source file of the mathematics (``ppps/*.py``) and the versions of Python, SymPy and python-flint: a change to
any source computes the result again.  Without the variable nothing is written.

Examples
--------
>>> import os
>>> from unittest import mock
>>> calls = []
>>> @shared_result
... def answer():
...     calls.append(1)
...     return 42
>>> with mock.patch.dict(os.environ, {SHARED_RESULTS_VARIABLE: ""}):  # no folder: kept in the process only
...     answer(), answer(), len(calls)
(42, 42, 1)
"""
from __future__ import annotations

import contextlib
import fcntl
import functools
import hashlib
import os
import pickle
import sys
from pathlib import Path

__all__ = ["shared_result", "SHARED_RESULTS_VARIABLE", "source_key"]

#: the environment variable naming the folder of shared results (unset: kept in the process only)
SHARED_RESULTS_VARIABLE = "PPPS_SHARED_RESULTS"
_PACKAGE = Path(__file__).resolve().parent


@functools.lru_cache(maxsize=None)
def source_key() -> str:
    """A digest of the mathematics' source files (``ppps/*.py``) and the versions of Python, SymPy and
    python-flint."""
    from importlib import metadata

    h = hashlib.sha256(sys.version.encode())
    for name in ("sympy", "python-flint"):
        try:
            h.update(f"{name} {metadata.version(name)}".encode())
        except metadata.PackageNotFoundError:
            h.update(f"{name} absent".encode())
    for path in sorted(_PACKAGE.glob("*.py")):
        h.update(str(path.relative_to(_PACKAGE)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


_ABSENT = object()


def _read(path: Path):
    """The result kept in ``path``, or ``_ABSENT`` (no file, or one that cannot be read: it is computed again)."""
    try:
        value = pickle.loads(path.read_bytes())
    except Exception:  # noqa: BLE001 - absent, truncated or written by another version
        return _ABSENT
    try:
        os.utime(path)  # the time of its last use: the book's driver removes results unused for weeks
    except OSError:
        pass
    return value


@contextlib.contextmanager
def _computing(path: Path):
    """Hold the lock file of ``path`` while its result is computed (``fcntl.flock``: released when the process ends
    however it ends); without a folder that can hold it, nothing is locked."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        handle = open(path.with_name(path.name + ".lock"), "a")
    except OSError:
        yield
        return
    with handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        yield


def shared_result(function):
    """Decorate a function without arguments: its result is computed once per build (see the module).

    A file that cannot be read (absent, truncated, written by another version) is ignored and the
    result computed; it is written atomically (a temporary file renamed).  While one process computes it, it holds
    a lock file beside it: another process that needs the same result waits, then reads the file, instead of
    computing it a second time (the book's kernels run two at a time and often need the same result at once).
    """
    name = f"{function.__module__}.{function.__qualname__}"

    @functools.lru_cache(maxsize=None)
    @functools.wraps(function)
    def wrapper():
        folder = os.environ.get(SHARED_RESULTS_VARIABLE)
        if not folder:
            return function()
        path = Path(folder) / f"{name}-{source_key()[:20]}.pickle"
        value = _read(path)
        if value is not _ABSENT:
            return value
        # one process computes it, the others wait for its file (kernels started together need the same result)
        with _computing(path):
            value = _read(path)
            if value is not _ABSENT:
                return value
            value = function()
            try:
                for old in path.parent.glob(f"{name}-*.pickle"):
                    if old != path:
                        old.unlink(missing_ok=True)
                tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
                tmp.write_bytes(pickle.dumps(value))
                os.replace(tmp, path)
            except OSError:  # a read-only or full disk: the result is still returned
                pass
        return value

    return wrapper
