"""mypy passes on the pure layers a user builds on: the model and the scenario."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: the layers whose types are checked, and the shared error base they use
CHECKED = ["sumo_mobility/model", "sumo_mobility/scenario", "sumo_mobility/errors.py"]


def test_mypy_passes_on_the_model_and_scenario_layers():
    run = subprocess.run([sys.executable, "-m", "mypy", "--ignore-missing-imports",
                          "--follow-imports=silent", "--no-error-summary", *CHECKED],
                         cwd=REPO, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr


def test_the_package_ships_its_types():
    assert (REPO / "sumo_mobility" / "py.typed").is_file()
