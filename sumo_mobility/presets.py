"""Named parameter sets fitted by ``sumo-mobility paper`` and shipped with the package.

``presets.json`` is written by ``sumo-mobility paper --write-presets``; a test
refits from the paper's tables and checks that it still matches.
"""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources

from .params import ModelParams

PRESETS_FILE = "presets.json"


@lru_cache(maxsize=1)
def _raw() -> dict:
    return json.loads(resources.files(__package__).joinpath(PRESETS_FILE).read_text())


def names() -> list[str]:
    return sorted(_raw()["presets"])


def get(name: str, **overrides) -> ModelParams:
    """The preset ``name`` with optional flat overrides (``mass_kg=1200``)."""
    presets = _raw()["presets"]
    if name not in presets:
        raise ValueError(f"unknown vehicle preset {name!r}; known: {sorted(presets)}")
    p = ModelParams.from_flat(presets[name]["params"])
    return p.with_values(**overrides) if overrides else p


def to_json(calibration) -> str:
    """The presets file for a :class:`~sumo_mobility.calibration.Calibration`."""
    out = {"fit_on": calibration.fit_on, "static_gain_N_per_N": calibration.static_gain,
           "presets": {}}
    for r in calibration.readings:
        if r.rms_log_error_diagonal is None:
            continue  # a reading that cannot reproduce the table is not offered as a vehicle
        out["presets"][r.name] = {"description": r.description, "params": r.params.flat(),
                                  "rms_log_error_diagonal": r.rms_log_error_diagonal,
                                  "rms_log_error_full": r.rms_log_error_full}
    return json.dumps(out, indent=2, sort_keys=True) + "\n"
