"""sumo_mobility: the internal-factor driveline model of vehicular mobility, for SUMO."""

from .params import EngineParams, GovernorParams, ModelParams, TransmissionParams, VehicleParams  # noqa: F401
from .presets import get as preset  # noqa: F401
from .runner import run  # noqa: F401

__version__ = "0.1.0"
