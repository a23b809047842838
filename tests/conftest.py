import subprocess
import sys

import pytest

from ppps.book import ROOT


@pytest.fixture(scope="session")
def built_book():
    """One build of the book through the driver per test session (cached runs are not re-executed)."""
    proc = subprocess.run([sys.executable, "-m", "ppps.book"], cwd=ROOT, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc
