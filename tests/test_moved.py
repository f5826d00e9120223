"""The module paths of 0.1 keep working, with a deprecation warning, as CHANGELOG.md says."""

from __future__ import annotations

import importlib
import json
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_mobility._moved import MOVED

REPO = Path(__file__).resolve().parents[1]


#: run in a fresh interpreter: an alias is made (and warns) once per process
CHECK = """
import importlib, json, sys, warnings
from sumo_mobility._moved import MOVED
bad = []
for old, new in MOVED.items():
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        alias = importlib.import_module("sumo_mobility." + old)
    real = importlib.import_module("sumo_mobility." + new)
    if not any(issubclass(x.category, DeprecationWarning) and "sumo_mobility." + new
               in str(x.message) for x in w):
        bad.append(old + ": no DeprecationWarning naming the new path")
    names = [n for n in vars(real) if not n.startswith("__")]
    if not names or any(getattr(alias, n) is not getattr(real, n) for n in names):
        bad.append(old + ": does not forward every attribute")
print(json.dumps(bad))
"""


def test_every_old_module_path_warns_and_forwards():
    run = subprocess.run([sys.executable, "-c", CHECK], capture_output=True, text=True,
                         cwd=REPO, timeout=300)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout.splitlines()[-1]) == []


def test_every_old_path_is_in_the_changelog():
    text = (REPO / "CHANGELOG.md").read_text()
    missing = [old for old in MOVED if f"`sumo_mobility.{old}`" not in text]
    assert not missing


def test_the_public_names_need_no_old_path():
    import sumo_mobility
    for name in ("run", "run_batch", "preset", "load_scenario", "Session", "RunResult",
                 "StepCommands", "SumoMobilityError"):
        assert getattr(sumo_mobility, name) is not None
    sim = importlib.import_module("sumo_mobility.simulation")
    assert sim.Session is sumo_mobility.Session


def test_an_unknown_old_name_is_still_an_import_error():
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("sumo_mobility.no_such_module")
