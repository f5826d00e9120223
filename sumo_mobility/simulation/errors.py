"""The simulation layer's error: SUMO failed or refused the scenario."""

from __future__ import annotations

from ..errors import SumoMobilityError


class SimulationError(SumoMobilityError, RuntimeError):
    """SUMO failed or refused the scenario; the message says what SUMO said."""
