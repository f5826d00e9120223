"""Nothing blocks forever (issue 13): ``--rerun connect`` with nothing listening, with the
fallback to a .rrd in the run folder, and with a "viewer" that accepts the connection and
never reads.  Real components: the CLI or ``simulation.run`` in a child process (so that a
hang is a failed test, bounded by ``subprocess.run(timeout=...)``), real sockets on loopback.
"""

import socket
import subprocess
import sys
import textwrap
import threading
import time

import pytest
from conftest import REPO

from sumo_mobility import scenario
from sumo_mobility.simulation.rerun_log import EXIT_GRACE_S, TIMEOUT_S, RerunOptions

SC = REPO / "scenarios"
#: Python, SUMO and Rerun start-up and the short run itself, on a loaded 2-core machine [s]
MARGIN_S = 40.0
CLI = [sys.executable, "-m", "sumo_mobility.cli"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _address(port: int) -> str:
    return f"rerun+http://127.0.0.1:{port}/proxy"


def _run(args, timeout_s: float):
    """The command's result and how long it took [s]; a hang fails the test at timeout_s."""
    t0 = time.monotonic()
    p = subprocess.run(args, cwd=REPO, capture_output=True, text=True, timeout=timeout_s)
    return p, time.monotonic() - t0


def _python(code: str, timeout_s: float):
    return _run([sys.executable, "-c", textwrap.dedent(code)], timeout_s)


class StalledViewer:
    """Listens on 127.0.0.1, accepts every connection and holds it open, never reading."""

    def __init__(self):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen()
        self.port = self.sock.getsockname()[1]
        self.held: list[socket.socket] = []
        self._thread = threading.Thread(target=self._accept, daemon=True)

    def _accept(self):
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:  # closed: the test is over
                return
            self.held.append(conn)

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self.sock.shutdown(socket.SHUT_RDWR)  # wakes the accept (a close alone does not)
        self.sock.close()
        for c in self.held:
            c.close()
        self._thread.join(5)


def test_connect_with_nothing_listening_is_one_clear_error_before_the_run(tmp_path):
    address, out = _address(_free_port()), tmp_path / "out"
    p, took = _run(CLI + ["run", str(SC / "paper_track.toml"), "--no-progress",
                          "--rerun", "connect", "--rerun-address", address, "--out", str(out)],
                   TIMEOUT_S + MARGIN_S)
    print(f"nothing listening: exit {p.returncode} after {took:.2f} s")
    assert p.returncode != 0
    assert "Traceback" not in p.stderr + p.stdout
    named = [line for line in p.stderr.splitlines() if address in line]
    assert len(named) == 1, p.stderr
    assert named[0].startswith("sumo-mobility run: error: no Rerun viewer at " + address)
    assert "connection refused" in named[0]
    assert "`rerun --port" in named[0] and "--rerun save" in named[0]
    # before the run: no summary, and nothing of the run in --out (a failure record at most)
    assert "Corridor travel times" not in p.stdout
    left = {x.name for x in out.iterdir()} if out.exists() else set()
    assert left <= {"run_failed.json"}, left
    assert not [x for x in tmp_path.rglob("*") if x.suffix in (".csv", ".rrd", ".partial")]
    assert not list(tmp_path.glob(".out.partial-*"))
    assert took < TIMEOUT_S + MARGIN_S


@pytest.mark.sumo
def test_an_unreachable_viewer_can_fall_back_to_a_rrd_in_the_run_folder(tmp_path):
    address, out = _address(_free_port()), tmp_path / "out"
    p, took = _python(f"""
        from dataclasses import replace
        from sumo_mobility import scenario, simulation
        s = scenario.load({str(SC / "paper_track.toml")!r}, [
            ("rerun.mode", "connect"), ("rerun.address", {address!r})])
        s = scenario.with_changes(s, rerun=replace(s.rerun, on_unreachable="save"))
        r = simulation.run(s, {str(out)!r})
        print("rrd", r.files["rerun"])
        print("rows", len(r.travel_times))
        """, TIMEOUT_S + MARGIN_S)
    print(f"fallback to save: exit {p.returncode} after {took:.2f} s")
    assert p.returncode == 0, p.stderr
    assert "Traceback" not in p.stderr
    warned = [line for line in p.stderr.splitlines() if address in line]
    assert len(warned) == 1 and "paper_track.rrd in the run folder" in warned[0], p.stderr
    assert f"rrd {out / 'paper_track.rrd'}" in p.stdout and "rows 1" in p.stdout
    assert (out / "paper_track.rrd").stat().st_size > 0
    assert (out / "travel_times.csv").is_file()
    from rerun.chunk import RrdReader
    assert "/vehicles" in {c.entity_path for c in RrdReader(out / "paper_track.rrd").stream()}


@pytest.mark.sumo
def test_the_fallback_is_chosen_on_the_command_line(tmp_path):
    out = tmp_path / "out"
    p, _ = _run(CLI + ["run", str(SC / "paper_track.toml"), "--no-progress",
                       "--rerun", "connect", "--rerun-address", _address(_free_port()),
                       "--set", "rerun.on_unreachable=save", "--out", str(out)],
                TIMEOUT_S + MARGIN_S)
    assert p.returncode == 0, p.stderr
    assert (out / "paper_track.rrd").stat().st_size > 0


@pytest.mark.sumo
def test_a_viewer_that_never_reads_does_not_hang_the_run(tmp_path):
    out = tmp_path / "out"
    bound = TIMEOUT_S + EXIT_GRACE_S + MARGIN_S
    with StalledViewer() as viewer:
        address = _address(viewer.port)
        p, took = _run(CLI + ["run", str(SC / "paper_track.toml"), "--no-progress",
                              "--rerun", "connect", "--rerun-address", address,
                              "--out", str(out)], bound)
        connections = len(viewer.held)
    print(f"viewer never reads: exit {p.returncode} after {took:.2f} s")
    assert p.returncode == 0, p.stderr
    assert connections >= 2  # the check before the run, then the SDK's own
    assert "Traceback" not in p.stderr + p.stdout
    # the run's results are printed and written
    assert "Corridor travel times" in p.stdout and "track_1000m" in p.stdout
    for name in ("travel_times.csv", "corridor_summary.csv", "run_stats.json"):
        assert (out / name).is_file(), name
    warned = [line for line in p.stderr.splitlines() if address in line]
    assert len(warned) == 1, p.stderr
    assert f"did not take the end of the recording within {TIMEOUT_S:g} s" in warned[0]
    assert took < bound


def test_the_wait_at_the_end_is_the_options_timeout(tmp_path):
    """In one process: ``close`` returns after about ``timeout_s``, not ``TIMEOUT_S``."""
    with StalledViewer() as viewer:
        p, _ = _python(f"""
            import time
            from types import SimpleNamespace
            import numpy as np
            from sumo_mobility.simulation.rerun_log import RerunLogger, RerunOptions
            opt = RerunOptions(mode="connect", address={_address(viewer.port)!r},
                               timeout_s=1.5)
            lg = RerunLogger(opt, SimpleNamespace(name="stalled", seed=1), None)
            for k in range(200):
                lg.log_vehicles(float(k), [f"v{{i}}" for i in range(300)],
                                np.random.rand(300, 2), np.random.rand(300))
            t0 = time.monotonic()
            lg.close()
            print("close took", time.monotonic() - t0)
            """, TIMEOUT_S + EXIT_GRACE_S + MARGIN_S)
    assert p.returncode == 0, p.stderr
    took = float(p.stdout.split("close took")[1])
    assert 1.0 < took < 1.5 + 1.0, took
    assert p.stderr.count("did not take the end of the recording within 1.5 s") == 1


@pytest.mark.parametrize("changes, words", [
    ({"timeout_s": 0}, "rerun.timeout_s must be a number of seconds > 0, got 0"),
    ({"timeout_s": -2.5}, "got -2.5"),
    ({"timeout_s": float("inf")}, "rerun.timeout_s"),
    ({"timeout_s": True}, "rerun.timeout_s"),
    ({"on_unreachable": "later"}, "rerun.on_unreachable must be one of .* got 'later'"),
    ({"mode": "connect", "address": "127.0.0.1:9876"}, "rerun.address must look like"),
    ({"mode": "connect", "address": "rerun+http://:9876/proxy"}, "rerun.address"),
])
def test_bad_timeout_and_fallback_settings_are_named(changes, words):
    with pytest.raises(ValueError, match=words):
        RerunOptions(**changes)


def test_a_malformed_address_is_named_when_the_scenario_is_read():
    with pytest.raises(scenario.ScenarioError, match="rerun.address must look like"):
        scenario.load(SC / "paper_track.toml", [("rerun.mode", "connect"),
                                                ("rerun.address", "localhost:9876")])
