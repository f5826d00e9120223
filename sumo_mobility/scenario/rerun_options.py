"""The options of a run's Rerun recording, as a scenario's ``[rerun]`` table gives them.

They live with the scenario, not with the logger, so that reading a scenario never imports
the Rerun SDK; :mod:`sumo_mobility.simulation.rerun_log` acts on them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from urllib.parse import urlsplit

from ..errors import SumoMobilityError

MODES = ("off", "save", "spawn", "connect")
#: What ``connect`` does when nothing accepts a connection at the address: stop with a
#: :class:`RerunError` before the run, or save the .rrd in the run folder (with a warning).
ON_UNREACHABLE = ("error", "save")
#: The longest any wait on Rerun may take [s]: the check that the viewer is there before a
#: run, and the flush and disconnect at its end.  A viewer on loopback or a LAN takes the last
#: of a run's recording in well under a second (a 1,000-vehicle corridor run ends with a few
#: MB), so 10 s leaves a slow link ample room, while a viewer that stopped reading costs the
#: user a pause of 10 s, not a run that never returns (the SDK's own flush has no bound).
TIMEOUT_S = 10.0
#: The schemes the SDK accepts, with the port each implies when the address names none.
_SCHEME_PORTS = {"rerun+http": 80, "rerun+https": 443, "rerun": 443}


class RerunOptionsError(SumoMobilityError, ValueError):
    """A ``[rerun]`` option that can't be used; the message names the key and the value.
    A ValueError still, so that code catching those (and the scenario loader, which adds
    the file's name) goes on working."""


@dataclass(frozen=True)
class RerunOptions:
    """Where logs go and how much.

    mode : ``off``, ``save`` (a .rrd in the run folder; no viewer needed), ``spawn`` (a
        local viewer) or ``connect`` (a running viewer at ``address``)
    address : for ``connect``, e.g. ``rerun+http://127.0.0.1:9876/proxy``
    every_n_steps : log vehicle points every N simulation steps (the sampled vehicles'
        series are kept at every step); the default 2 holds logging's cost at about
        1,000 running vehicles under 15 % of the run (bench/rerun_overhead.py)
    series_vehicles : how many vehicles get time series (the first to depart)
    timeout_s : the longest any wait on Rerun may take [s]: for ``connect`` the check that
        the viewer accepts a connection before the run, and for every mode the flush and
        disconnect at the end (``TIMEOUT_S``: why 10 s)
    on_unreachable : for ``connect``, when nothing accepts a connection at ``address``:
        ``error`` (stop before the run, saying how to start a viewer) or ``save`` (save the
        .rrd in the run folder instead, with a warning)
    """

    mode: str = "save"
    address: str | None = None
    every_n_steps: int = 2
    series_vehicles: int = 50
    timeout_s: float = TIMEOUT_S
    on_unreachable: str = "error"

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise RerunOptionsError(f"rerun.mode must be one of {MODES}, got {self.mode!r}")
        if self.mode == "connect" and not self.address:
            raise RerunOptionsError("rerun.mode 'connect' needs rerun.address")
        if not (isinstance(self.every_n_steps, int) and self.every_n_steps >= 1):
            raise RerunOptionsError(f"rerun.every_n_steps must be an integer >= 1, "
                                    f"got {self.every_n_steps!r}")
        if not (isinstance(self.series_vehicles, int) and self.series_vehicles >= 0):
            raise RerunOptionsError(f"rerun.series_vehicles must be an integer >= 0, "
                                    f"got {self.series_vehicles!r}")
        t = self.timeout_s
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not math.isfinite(t) \
                or t <= 0:
            raise RerunOptionsError(f"rerun.timeout_s must be a number of seconds > 0, "
                                    f"got {t!r}")
        if self.on_unreachable not in ON_UNREACHABLE:
            raise RerunOptionsError(f"rerun.on_unreachable must be one of {ON_UNREACHABLE}, "
                                    f"got {self.on_unreachable!r}")
        if self.mode == "connect" and self.address:  # (no address: refused above)
            viewer_endpoint(self.address)  # a malformed address is named before the run


def viewer_endpoint(address: str) -> tuple[str, int]:
    """(host, port) of a ``rerun+http://HOST:PORT/proxy`` address; a RerunOptionsError (a
    ValueError) naming ``rerun.address`` for anything else."""
    try:
        parts = urlsplit(address)
        host, port = parts.hostname, parts.port
    except (ValueError, AttributeError, TypeError):
        host = port = parts = None
    if parts is None or parts.scheme not in _SCHEME_PORTS or not host:
        raise RerunOptionsError(f"rerun.address must look like rerun+http://HOST:PORT/proxy "
                                f"(scheme one of {tuple(_SCHEME_PORTS)}), got {address!r}")
    return host, port if port is not None else _SCHEME_PORTS[parts.scheme]
