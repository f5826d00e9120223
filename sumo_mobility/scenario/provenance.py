"""Which software made a result: recorded in every run, batch manifest and study summary.

A result is only comparable with another made by the same SUMO and the same model code,
so the versions travel with it, and a batch refuses to add runs to a folder whose runs
another version made (unless told to).
"""

from __future__ import annotations

import platform
from functools import lru_cache
from importlib import metadata

#: The distributions whose versions decide a result.
PACKAGES = ("sumo-mobility", "eclipse-sumo", "libsumo", "sumolib", "numpy", "scipy", "pandas",
            "numba")


@lru_cache(maxsize=1)
def versions() -> dict[str, str]:
    """{distribution: version} of what makes a result, and the Python that ran it."""
    out = {}
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    out["python"] = platform.python_version()
    return out


#: The versions that must agree for runs to be pooled (numpy and the like may differ).
DECISIVE = ("sumo-mobility", "eclipse-sumo", "libsumo", "sumolib")


def mismatch(recorded: dict, current: dict | None = None) -> dict[str, tuple]:
    """{name: (recorded, current)} for each decisive version that differs."""
    current = versions() if current is None else current
    return {k: (recorded.get(k), current.get(k)) for k in DECISIVE
            if recorded.get(k) != current.get(k)}


__all__ = ["versions", "mismatch", "PACKAGES", "DECISIVE"]
