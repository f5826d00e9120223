"""sumo_mobility: the internal-factor driveline model of vehicular mobility, for SUMO.

The layers, each a subpackage that imports only those after it::

    cli → studies → simulation → scenario → network → model      (paper, maintenance → model)

``run``, ``run_batch``, ``preset`` and ``load_scenario`` are the entry points; the step API
(``Session``, ``StepCommands``, ``Observer``, ``RunResult``) is imported when first used.
"""

from . import _moved
from .errors import SumoMobilityError  # noqa: F401
from .model.params import (  # noqa: F401
    EngineParams,
    GovernorParams,
    ModelParams,
    TransmissionParams,
    VehicleParams,
)
from .model.presets import get as preset  # noqa: F401
from .scenario import load as load_scenario  # noqa: F401
from .simulation.runner import run  # noqa: F401

_moved.install()

#: the step API, imported when first used (it brings numpy, pandas and libsumo with it)
_SIMULATION = ("Session", "StepCommands", "Observer", "RunResult", "SimulationError")


def __getattr__(name):
    if name in _SIMULATION:
        from . import simulation
        return getattr(simulation, name)
    raise AttributeError(f"module 'sumo_mobility' has no attribute {name!r}")


def run_batch(sweep, out=None, **kwargs):
    """Run a sweep file; see :func:`sumo_mobility.studies.batch.run_batch`."""
    from .studies.batch import run_batch as _run_batch
    return _run_batch(sweep, out, **kwargs)


__version__ = "0.1.0"
