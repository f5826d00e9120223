"""The shipped example scripts run as a user runs them."""

import re
import subprocess
import sys

import pytest
from conftest import REPO

pytestmark = pytest.mark.sumo


def test_the_signal_example_drives_signals_beside_the_controller():
    run = subprocess.run([sys.executable, str(REPO / "examples" / "signal_priority.py"),
                          "--end", "600"], capture_output=True, text=True, timeout=300,
                         cwd=REPO)
    assert run.returncode == 0, run.stderr
    held = int(re.search(r"held a phase (\d+) times", run.stdout).group(1))
    assert held > 0  # the user's own TraCI calls took effect in the same simulation
    assert "main_eastbound" in run.stdout and "Traceback" not in run.stderr
