"""Shared fixtures: one book build per test session, and throw-away copies of the repository.

Tests that read the built book use :func:`built_book`, which runs ``python -m ppps.book`` once.
Tests that break something (a reference, a parameter, a notebook) work in a copy made by
:func:`repo_copy`: the copy holds the sources, the executed notebooks and the run cache, so the
driver run there only re-executes what the test changes.  :func:`built_archive` is the ``make
dist`` archive of that build, made once.

A reader's virtual environment for ``tests/test_rerun.py`` takes a minute or two of ``pip install``,
mostly waiting for the package index: when a selected test needs it, :func:`pytest_collection_finish`
starts the rerun box's first two commands (``ppps.book.rerun.setup_commands``) in the background, in
a fresh folder holding a copy of ``environment.txt``, and :func:`reader_environment` waits for them
(the test then checks that the site serves that very file).
"""
from __future__ import annotations

import contextlib
import functools
import hashlib
import http.server
import os
import shutil
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import pytest
from hypothesis import settings

from ppps.book import HTML, ROOT
from ppps.book.driver import CACHE
from ppps.memo import SHARED_RESULTS_VARIABLE

# The results for a general layout (ppps.memo) are kept in the driver's folder, as the book's kernels keep them:
# the two test processes compute each once between them, or read it from the last build of the same sources (its
# key holds every source file of the mathematics).  The determinism test's second build computes them again from
# nothing (the driver sets the variable to its copy's folder); a reader's commands do not see it (reader_env).
os.environ.setdefault(SHARED_RESULTS_VARIABLE, str(CACHE / "shared-results"))

# Property tests give the same examples every run (derandomized: drawn from a seed fixed by the test's
# name, no example database); a failing example found once is kept in its test with @example.
settings.register_profile("ppps", derandomize=True, database=None, print_blob=True)
settings.load_profile("ppps")

#: Never copied: the virtualenv, caches of tools, and generated output that a
#: copy either rebuilds or must not see (failed notebooks, screenshots, Sphinx staging).
_SKIP_TOP = {".venv", ".pytest_cache", ".hypothesis"}
_SKIP_BUILD = {"html", ".staging", ".html-new", ".html-old", ".html-previous", "failed", "screenshots"}


#: A test that needs the built book (through these fixtures, directly or not) is marked ``book``;
#: ``make check`` runs the others: unit tests and doctests, no book build.
BOOK_FIXTURES = {"built_book"}


#: Test modules that must run in one test process, one after the other: the PDF build copies the
#: PDF into the site, which the archive packs; the reader's checks and the citations' share one parse of each page.
SHARED_GROUPS = {"test_pdf": "pdf-and-archive", "test_dist": "pdf-and-archive",
                 # both read every page's reader text, parsed once (tests.test_reader._parts)
                 "test_reader": "reader-text", "test_references": "reader-text"}
#: Test modules whose tests each build in a copy of their own (no module fixture): spread test by test.
SPLIT_MODULES = {"test_variants"}


#: The modules that build the most, in the order the two test processes start them (``make test``
#: passes ``--no-loadscope-reorder``, so groups go out in collection order): the longest first, so
#: that neither process is left alone with a long build at the end; the unit tests fill the gaps.
LONGEST_FIRST = ("test_determinism", "test_designs", "test_variants", "test_pdf", "test_dist", "test_failures",
                 "test_rerun", "test_strict", "test_atlas", "test_browser", "test_reader", "test_views3d")


def _module_name(item) -> str:
    return item.module.__name__.rsplit(".", 1)[-1] if getattr(item, "module", None) else item.nodeid.split("::")[0]


def pytest_collection_modifyitems(config, items):
    rank = {m: i for i, m in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(_module_name(item), len(rank)))  # stable: the rest keep their order
    for item in items:
        if BOOK_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.book)
        # with ``pytest -n N --dist loadgroup`` (make test), each module runs whole in one process, so
        # its module fixtures (a build, a browser) are made once
        module = _module_name(item)
        group = item.nodeid if module in SPLIT_MODULES else SHARED_GROUPS.get(module, module)
        item.add_marker(pytest.mark.xdist_group(group))


@pytest.fixture(scope="session")
def built_book():
    """The book built once for the whole session by the driver; returns the finished process.

    With several test processes (``pytest -n``), each asks for the build under one file lock: the
    first builds, the others find every run's cache key unchanged and the HTML up to date.
    """
    proc = build_in_place()
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


def build_in_place() -> subprocess.CompletedProcess:
    """``python -m ppps.book`` in the repository itself, one test process at a time (a file lock)."""
    import fcntl

    lock = ROOT / "_build" / ".test-build.lock"
    lock.parent.mkdir(exist_ok=True)
    with open(lock, "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        return subprocess.run([sys.executable, "-m", "ppps.book"], cwd=ROOT, capture_output=True, text=True)


def _ignore(directory, names):
    d = Path(directory)
    if d == ROOT:
        return [n for n in names if n in _SKIP_TOP]
    if d == ROOT / "_build":
        return [n for n in names if n in _SKIP_BUILD]
    return [n for n in names if n == ".ipynb_checkpoints"]  # bytecode is copied: a copy's kernels need not compile


def copy_repository(dest: Path, with_html: bool = False) -> Path:
    """Copy the worktree to ``dest``: sources, executed notebooks, records and run cache.

    ``with_html`` also copies ``_build/html`` (the last good build), for tests that check it is
    left untouched.
    """
    shutil.copytree(ROOT, dest, ignore=_ignore, symlinks=True)
    if with_html:
        shutil.copytree(HTML, dest / "_build" / "html")
    return dest


def run_driver(root: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    """``python -m ppps.book ARGS`` run in the copy ``root`` (its own ``ppps`` on ``PYTHONPATH``)."""
    env = dict(os.environ, PYTHONPATH=str(root))
    env.pop("PPPS_RECORD_FILE", None)
    return subprocess.run([sys.executable, "-m", "ppps.book", *args], cwd=root, env=env,
                          capture_output=True, text=True, timeout=timeout)


def tree_digest(path: Path) -> str:
    """One hash over the relative names and bytes of every file under ``path``."""
    h = hashlib.sha256()
    for f in sorted(p for p in path.rglob("*") if p.is_file()):
        h.update(str(f.relative_to(path)).encode() + b"\0")
        h.update(hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()


@pytest.fixture
def repo_copy(built_book, tmp_path):
    """A factory: ``repo_copy(with_html=False)`` returns the root of a fresh copy of the repository."""
    made = []

    def make(with_html: bool = False) -> Path:
        dest = copy_repository(tmp_path / f"repo{len(made)}", with_html=with_html)
        made.append(dest)
        return dest

    return make


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def serve(directory: Path):
    """Serve ``directory`` over HTTP on 127.0.0.1 (a free port) in a thread; yield the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()


@pytest.fixture(scope="session")
def tools():
    """The helpers above, for test modules (``tools.run_driver``, ``tools.tree_digest``, ``tools.serve``)."""
    import types

    return types.SimpleNamespace(run_driver=run_driver, tree_digest=tree_digest, copy_repository=copy_repository,
                                 build_in_place=build_in_place, serve=serve, reader_env=reader_env)


@pytest.fixture(scope="session")
def built_archive(built_book, tmp_path_factory):
    """The ``make dist`` archive of the session's build (``ppps.book.dist.build_archive``), made once."""
    from ppps.book import dist

    return dist.build_archive(tmp_path_factory.mktemp("dist"))


# ---------------------------------------------------------------------------------------------
# A reader's virtual environment, made from the pinned environment by the rerun box's commands
# ---------------------------------------------------------------------------------------------
_reader: dict = {}


def reader_env() -> dict:
    """The environment of a reader's commands: this session's, without any path to the checkout."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "PPPS_RECORD_FILE", "PPPS_PROFILE_FILE",
                        SHARED_RESULTS_VARIABLE)}
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    env["PIP_NO_COMPILE"] = "1"  # faster: the kernel compiles only the modules it imports, once
    return env


def _start_reader_environment() -> None:
    """Run the rerun box's first two commands (create the venv, install environment.txt) in a new folder."""
    from ppps.book import rerun

    folder = Path(tempfile.mkdtemp(prefix="ppps-reader-"))
    shutil.copyfile(ROOT / "environment.txt", folder / "environment.txt")
    script = "\n".join(rerun.shell(c) for c in rerun.setup_commands()[:2])
    log = open(folder / "setup.log", "w")
    proc = subprocess.Popen(["bash", "-e", "-c", script], cwd=folder, env=reader_env(), stdout=log,
                            stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    _reader.update(folder=folder, proc=proc, log=log, script=script)


def pytest_collection_finish(session):
    """Start the reader's environment when a selected test needs it (``reader_environment``).

    Not in a pytest-xdist worker: every worker collects every test, and only the one that runs the
    tests needing it should make it (the fixture then starts it)."""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        return
    if not _reader and any("reader_environment" in getattr(item, "fixturenames", ()) for item in session.items):
        _start_reader_environment()


def pytest_sessionfinish(session, exitstatus):
    if _reader:
        proc = _reader["proc"]
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        _reader["log"].close()
        shutil.rmtree(_reader["folder"], ignore_errors=True)


@pytest.fixture(scope="session")
def reader_environment():
    """``(folder, script)``: the folder where the rerun box's first two commands ran (``folder/venv``
    made from ``folder/environment.txt``, a copy of the repository's), once they have finished."""
    if not _reader:
        _start_reader_environment()
    proc = _reader["proc"]
    proc.wait(timeout=1800)
    _reader["log"].flush()
    log = (_reader["folder"] / "setup.log").read_text(errors="replace")
    assert proc.returncode == 0, f"{_reader['script']}\nfailed:\n{log[-3000:]}"
    return _reader["folder"], _reader["script"]
