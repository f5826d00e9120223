"""The module paths of the flat package before the layers (0.1), kept as deprecated aliases.

``import sumo_mobility.batch`` still works and warns once that the module is now
``sumo_mobility.studies.batch``; the alias forwards every attribute to the new module.  The
moves are listed in CHANGELOG.md.  The aliases go in a later release.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import types
import warnings

#: old module (under sumo_mobility) → where it is now
MOVED = {
    "params": "model.params", "driveline": "model.driveline", "mobility": "model.mobility",
    "stepper": "model.stepper", "driver": "model.driver", "response": "model.response",
    "presets": "model.presets", "roadload": "model.roadload", "physical": "model.physical",
    "vehicle_classes": "model.vehicle_classes",
    "deterioration": "maintenance.deterioration", "economics": "maintenance.economics",
    "programme": "maintenance.programme", "road_user_cost": "maintenance.road_user_cost",
    "paper_tables": "paper.tables", "calibration": "paper.calibration",
    "paper_report": "paper.report", "paper_compare": "paper.compare", "plots": "paper.plots",
    "sumocfg": "scenario.sumocfg", "sweep": "scenario.sweep", "closure": "scenario.closure",
    "provenance": "scenario.provenance",
    "fleet": "simulation.fleet", "corridors": "simulation.corridors",
    "trips": "simulation.trips", "rerun_log": "simulation.rerun_log", "gui": "simulation.gui",
    "lockfile": "simulation.lockfile", "runner": "simulation.runner",
    "batch": "studies.batch", "worker": "studies.worker", "batch_report": "studies.batch_report",
    "prioritize": "studies.prioritize", "prioritize_report": "studies.prioritize_report",
    "study": "studies.prioritize_study", "cost_runs": "studies.cost_runs",
    "programme_study": "studies.programme_study",
    "programme_report": "studies.programme_report",
}
PACKAGE = __name__.rpartition(".")[0]


class _Alias(types.ModuleType):
    """A module that forwards every attribute to the module it moved to."""

    def __getattr__(self, name):
        target = self.__dict__.get("_target")
        if target is None or name.startswith("__"):
            raise AttributeError(name)
        return getattr(importlib.import_module(target), name)

    def __dir__(self):
        return dir(importlib.import_module(self.__dict__["_target"]))


class _Loader(importlib.abc.Loader):
    def create_module(self, spec):
        module = _Alias(spec.name)
        module.__dict__["_target"] = f"{PACKAGE}.{MOVED[spec.name.rpartition('.')[2]]}"
        return module

    def exec_module(self, module):
        old, target = module.__name__, module.__dict__["_target"]
        warnings.warn(f"{old} moved to {target}; import it from there (the old path goes in "
                      f"a later release; see CHANGELOG.md)", DeprecationWarning, stacklevel=3)
        module.__doc__ = f"Deprecated alias of {target}."
        importlib.import_module(target)


class _Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path=None, target=None):
        head, _, leaf = fullname.rpartition(".")
        if head == PACKAGE and leaf in MOVED:
            return importlib.util.spec_from_loader(fullname, _Loader())
        return None


def install() -> None:
    if not any(isinstance(f, _Finder) for f in sys.meta_path):
        sys.meta_path.append(_Finder())
