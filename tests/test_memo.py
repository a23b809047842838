"""Results for a general layout shared between the book's kernels (ppps.memo)."""
from __future__ import annotations

import pickle

from ppps import memo


def _counting():
    calls = []

    @memo.shared_result
    def result():
        calls.append(1)
        return {"value": [1, 2, 3]}

    return result, calls


def test_a_shared_result_is_computed_once_across_processes(tmp_path, monkeypatch):
    monkeypatch.setenv(memo.SHARED_RESULTS_VARIABLE, str(tmp_path))
    result, calls = _counting()
    assert result() == {"value": [1, 2, 3]} and len(calls) == 1
    files = list(tmp_path.glob("*.pickle"))
    assert len(files) == 1 and memo.source_key()[:20] in files[0].name, files
    assert pickle.loads(files[0].read_bytes()) == {"value": [1, 2, 3]}
    result.cache_clear()                      # another process: only the file is left
    assert result() == {"value": [1, 2, 3]} and len(calls) == 1
    files[0].write_bytes(b"not a pickle")     # an unreadable file is computed again and rewritten
    result.cache_clear()
    assert result() == {"value": [1, 2, 3]} and len(calls) == 2
    assert pickle.loads(files[0].read_bytes()) == {"value": [1, 2, 3]}
    assert not list(tmp_path.glob("*.tmp"))


def test_without_the_variable_nothing_is_written(tmp_path, monkeypatch):
    monkeypatch.delenv(memo.SHARED_RESULTS_VARIABLE, raising=False)
    monkeypatch.chdir(tmp_path)
    result, calls = _counting()
    assert result() == result() and len(calls) == 1
    assert not list(tmp_path.rglob("*"))



_TWO_PROCESSES = """
import sys, time
from ppps import memo

@memo.shared_result
def slow():
    with open(sys.argv[1], "a") as fh:
        fh.write("computed\\n")
    time.sleep(1.0)
    return 42

print(slow())
"""


def test_two_processes_started_together_compute_it_once(tmp_path):
    """While one process computes a shared result, another that needs it waits for the file."""
    import os
    import subprocess
    import sys

    from ppps.book import ROOT

    env = dict(os.environ, PYTHONPATH=str(ROOT), **{memo.SHARED_RESULTS_VARIABLE: str(tmp_path / "shared")})
    counter = tmp_path / "computed.txt"
    procs = [subprocess.Popen([sys.executable, "-c", _TWO_PROCESSES, str(counter)], env=env, stdout=subprocess.PIPE,
                              text=True) for _ in range(2)]
    outputs = [p.communicate(timeout=60)[0].strip() for p in procs]
    assert outputs == ["42", "42"] and all(p.returncode == 0 for p in procs), outputs
    assert counter.read_text().splitlines() == ["computed"], counter.read_text()


def test_reading_a_result_marks_it_used_and_the_driver_prunes_the_unused(tmp_path, monkeypatch):
    """A result read by a kernel gets a fresh time; results no build has used for weeks are removed."""
    import os
    import time

    from ppps.book.sphinx_cache import UNUSED_DAYS, prune_unused

    monkeypatch.setenv(memo.SHARED_RESULTS_VARIABLE, str(tmp_path))
    result, calls = _counting()
    result()
    kept = next(tmp_path.glob("*.pickle"))
    stale = tmp_path / "gone-0123.pickle"
    stale.write_bytes(pickle.dumps(1))
    old = time.time() - (UNUSED_DAYS + 5) * 86400
    for path in (kept, stale):
        os.utime(path, (old, old))
    result.cache_clear()
    assert result() == {"value": [1, 2, 3]} and len(calls) == 1   # read from the file, which is now fresh
    assert kept.stat().st_mtime > old + 86400
    assert prune_unused(tmp_path) >= 1 and kept.exists() and not stale.exists()
