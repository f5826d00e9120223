"""The controller's per-vehicle calls: the C++ loop (``_sumo_calls``) against libsumo's own
bindings, on a real simulation, and whole runs made either way, compared bit for bit."""

from __future__ import annotations

import os
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest
from conftest import REPO

from sumo_mobility import scenario, simulation
from sumo_mobility.scenario import with_changes
from sumo_mobility.simulation import SimulationError
from sumo_mobility.simulation import sumo_calls as sc

pytestmark = pytest.mark.sumo

libsumo = pytest.importorskip("libsumo")


def _compiled_or_skip():
    module, why = sc.compiled_module(libsumo)
    if module is None:
        # CI installs a compiler with the project: there the loop must be built
        assert os.environ.get("CI") != "true", f"under CI=true the loop must be built: {why}"
        pytest.skip(f"the compiled calls are not built here ({why}); with a C++ compiler "
                    f"(g++), python -m pip install -e . builds them; .ci/run provides one")
    return sc.CompiledCalls(libsumo, module)


@pytest.fixture(scope="module")
def running():
    """A real simulation of the urban corridor, stepped until it has vehicles on the road.

    libsumo runs one simulation per process: the tests that use this one come before those
    that make whole runs (which close it)."""
    s = scenario.load(REPO / "scenarios" / "urban_corridor.toml")
    session = simulation.Session(with_changes(s, end_s=400.0), None)
    session.start()
    try:
        while len(libsumo.vehicle.getIDList()) < 30:
            session.step()
        yield session
    finally:
        session.close()


def _table(ids: list, seed: int) -> SimpleNamespace:
    """A fleet's columns for vehicles ``ids``: some past their edge's end (some of those
    already polling, some on a corridor's route), route indices SUMO's or not."""
    rng = np.random.default_rng(seed)
    n = len(ids)
    true_route = np.array([libsumo.vehicle.getRouteIndex(v) for v in ids], np.int64)
    return SimpleNamespace(
        ids=ids, v_prev=rng.uniform(0, 15, n), odo=rng.uniform(0, 500, n),
        end_odo=np.where(rng.random(n) < 0.6, 0.0, 1e9), polling=rng.random(n) < 0.3,
        corridors=rng.random(n) < 0.5,
        route_index=np.where(rng.random(n) < 0.5, true_route, true_route - 1),
        edge=rng.integers(0, 50, n), entry_odo=rng.uniform(-100, 0, n))


def _tracks(session, ids: list, seed: int) -> sc.Tracks:
    """The run's own lookups, with some routes replaced by ones whose edges SUMO doesn't
    drive (a route SUMO replaced looks so to the controller)."""
    rng = np.random.default_rng(seed)
    routes = dict(session.ctl.routes)
    for v in ids:
        if rng.random() < 0.3:
            routes[v] = routes[v][1:] + routes[v][:1]
    net = session.net
    return sc.Tracks(routes, net.lane_edge, net.lane_length, net.length.tolist())


WRITTEN = ("odo", "polling", "route_index", "edge", "entry_odo", "end_odo")


@pytest.mark.parametrize("ballistic", [False, True])
def test_both_ways_sense_the_same_as_libsumos_getters(running, ballistic):
    compiled, python = _compiled_or_skip(), sc.PythonCalls(libsumo)
    ids = list(libsumo.vehicle.getIDList())
    table, tracks = _table(ids, 7), _tracks(running, ids, 3)
    before = SimpleNamespace(**{k: np.copy(v) if k != "ids" else v
                                for k, v in vars(table).items()})
    twin = SimpleNamespace(**{k: np.copy(v) if k != "ids" else v
                              for k, v in vars(table).items()})
    dt = 0.5
    seen = compiled.sense(table, dt, ballistic, tracks)
    by_python = python.sense(twin, dt, ballistic, tracks)
    for field in ("speeds", "moved", "odo0"):  # both ways, the same values and writes
        np.testing.assert_array_equal(getattr(seen, field), getattr(by_python, field))
    assert (seen.crossed, seen.entered, seen.stale) == (by_python.crossed, by_python.entered,
                                                        by_python.stale)
    for column in WRITTEN:
        np.testing.assert_array_equal(getattr(table, column), getattr(twin, column))
    # and the values libsumo's getters and the odometer's rule give
    speeds = np.array([libsumo.vehicle.getSpeed(v) for v in ids])
    np.testing.assert_array_equal(seen.speeds, speeds)
    assert speeds.max() > 0  # moving vehicles, not a column of zeros
    moved = (0.5 * (speeds + before.v_prev) if ballistic else speeds) * dt
    np.testing.assert_array_equal(seen.moved, moved)
    np.testing.assert_array_equal(seen.odo0, before.odo)
    np.testing.assert_array_equal(table.odo, before.odo + moved)
    past = table.odo >= before.end_odo
    assert seen.crossed == [(i, before.route_index[i], before.end_odo[i])
                            for i in np.flatnonzero(past & ~before.polling & before.corridors)]
    _check_movers(seen, table, before, tracks, past, ids)


def _check_movers(seen, table, before, tracks, past, ids):
    """Who moved on to a next route index (by libsumo's getters) entered its edge, where its
    lane is on it (the fleet's columns the new edge's), or is listed stale (left alone)."""
    route = np.array([libsumo.vehicle.getRouteIndex(v) for v in ids], np.int64)
    movers = np.flatnonzero(past & (route != before.route_index) & (route >= 0))
    assert 0 < movers.size < len(ids)  # the case is neither empty nor everyone
    entered, stale = [], []
    expect = SimpleNamespace(**{c: getattr(before, c).copy() for c in WRITTEN})
    expect.odo, expect.polling = table.odo, before.polling | past
    for i in movers.tolist():
        vid, r = ids[i], int(route[i])
        lane, pos = libsumo.vehicle.getLaneID(vid), libsumo.vehicle.getLanePosition(vid)
        edge = tracks.routes[vid][r] if r < len(tracks.routes[vid]) else -1
        if tracks.lane_edge.get(lane, -2) != edge:
            stale.append((i, r, lane, pos))
            continue
        entry = table.odo[i] - pos
        expect.route_index[i], expect.edge[i], expect.entry_odo[i] = r, edge, entry
        expect.end_odo[i], expect.polling[i] = entry + tracks.lane_length[lane], False
        if before.corridors[i]:
            entered.append((i, int(before.route_index[i]), r, entry))
    assert seen.entered == entered and seen.stale == stale
    assert entered and stale and len(entered) + len(stale) < movers.size  # every kind seen
    for column in WRITTEN:
        np.testing.assert_array_equal(getattr(table, column), getattr(expect, column))


def test_a_command_reaches_the_vehicles_its_rows_name(running):
    compiled = _compiled_or_skip()
    ids = list(libsumo.vehicle.getIDList())
    before = {v: libsumo.vehicle.getSpeedFactor(v) for v in ids}
    rows = np.array([2, 0], np.int64)
    values = np.array([0.81, 0.93])
    sent = np.full(len(ids), np.nan)
    compiled.send("speed_factor", ids, rows, values, sent)
    assert libsumo.vehicle.getSpeedFactor(ids[2]) == 0.81
    assert libsumo.vehicle.getSpeedFactor(ids[0]) == 0.93
    assert libsumo.vehicle.getSpeedFactor(ids[1]) == before[ids[1]]  # not in rows: untouched
    assert sent[2] == 0.81 and sent[0] == 0.93  # each noted in its row
    assert np.isnan(np.delete(sent, [0, 2])).all()
    for i in (0, 2):
        libsumo.vehicle.setSpeedFactor(ids[i], before[ids[i]])


@pytest.mark.parametrize("call", ["get_speeds", "sense", "send", "departing"])
def test_an_unknown_vehicle_is_sumos_error_not_a_crash(running, call):
    compiled = _compiled_or_skip()
    ids = ["no_such_vehicle"]
    with pytest.raises(libsumo.TraCIException, match="no_such_vehicle"):
        if call == "get_speeds":
            compiled.get_speeds(ids)
        elif call == "sense":
            one = np.zeros(1)
            compiled.sense(SimpleNamespace(
                ids=ids, v_prev=one, odo=one.copy(), end_odo=one.copy(),
                polling=np.zeros(1, bool), corridors=np.zeros(1, bool),
                route_index=np.zeros(1, np.int64), edge=np.zeros(1, np.int64),
                entry_odo=one.copy()), 1.0, False, sc.Tracks({}, {}, {}, []))
        elif call == "departing":
            compiled.departing(ids)
        else:
            compiled.send("speed", ids, np.zeros(1, np.int64), np.ones(1), np.zeros(1))


@pytest.mark.parametrize("rows, values, error", [
    (np.array([5], np.int64), np.ones(1), IndexError),  # a row past the ids
    (np.array([-1], np.int64), np.ones(1), IndexError),
    (np.array([0], np.int32), np.ones(1), TypeError),  # not int64
    (np.array([0], np.int64), np.ones(1, np.float32), TypeError),  # not float64
    (np.array([0, 0], np.int64), np.ones(1), ValueError),  # sizes differ
])
def test_bad_arguments_are_refused_before_any_call(running, rows, values, error):
    compiled = _compiled_or_skip()
    ids = list(libsumo.vehicle.getIDList())[:1]
    sent = np.zeros(1)
    with pytest.raises(error):
        compiled._m.send_speeds(ids, rows, values, sent)
    assert sent[0] == 0.0  # nothing noted


@pytest.mark.parametrize("column, value, error", [
    ("odo", np.zeros(2), ValueError),  # a value per vehicle
    ("polling", np.zeros(1, np.int64), TypeError),  # bool
    ("route_index", np.zeros(1), TypeError),  # int64
    ("v_prev", np.zeros((1, 1)), TypeError),  # 1-d
    ("edge", np.zeros(1, np.int32), TypeError),  # int64
    ("entry_odo", np.zeros(3), ValueError),
])
def test_sense_refuses_a_column_of_the_wrong_shape_or_type(running, column, value, error):
    compiled = _compiled_or_skip()
    ids = list(libsumo.vehicle.getIDList())[:1]
    table = _table(ids, 1)
    setattr(table, column, value)
    with pytest.raises(error, match=column):
        compiled.sense(table, 1.0, False, _tracks(running, ids, 1))


@pytest.mark.parametrize("tracks, error, match", [
    (("routes", {}, {}, []), TypeError, "three dicts and a list"),
    (({}, {}, {}), TypeError, r"\(routes, lane_edge"),
    (({}, {}, {}, []), KeyError, "no route for"),  # a mover whose route isn't known
])
def test_sense_refuses_lookups_of_the_wrong_kind(running, tracks, error, match):
    compiled = _compiled_or_skip()
    ids = list(libsumo.vehicle.getIDList())
    table = _table(ids, 7)
    table.end_odo[:], table.polling[:] = 0.0, False  # everyone past the end: movers too
    table.route_index[:] -= 1
    with pytest.raises(error, match=match):
        compiled._m.sense(ids, tuple(getattr(table, c) for c in (
            "v_prev", "odo", "end_odo", "polling", "corridors", "route_index", "edge",
            "entry_odo")), 1.0, False, tracks, *np.empty((3, len(ids))))


def test_both_ways_give_a_departures_getters_as_libsumo(running):
    """A departure's getters, from the C++ loop and from Python, are libsumo's own values,
    of libsumo's types (a route is a tuple of str)."""
    compiled, python = _compiled_or_skip(), sc.PythonCalls(libsumo)
    V = libsumo.vehicle
    ids = list(V.getIDList())
    got = compiled.departing(ids)
    assert len(got) == len(ids) > 0
    assert got == python.departing(ids) == [
        tuple(getattr(V, name)(v) for name in sc.DEPARTING) for v in ids]
    assert all(isinstance(g[1], tuple) and isinstance(g[2], int) for g in got)


def test_the_environment_variable_chooses_and_a_bad_value_says_so(monkeypatch):
    monkeypatch.setenv(sc.ENV_VAR, "python")
    assert isinstance(sc.vehicle_calls(libsumo), sc.PythonCalls)
    monkeypatch.setenv(sc.ENV_VAR, "fast")
    with pytest.raises(SimulationError, match=r"SUMO_MOBILITY_CALLS='fast'.*auto, python, "
                                              r"compiled"):
        sc.vehicle_calls(libsumo)
    traci = pytest.importorskip("traci")  # sumo-gui's runs: calls over a socket
    monkeypatch.setenv(sc.ENV_VAR, "compiled")
    with pytest.raises(SimulationError, match="traci is not libsumo"):
        sc.vehicle_calls(traci)
    monkeypatch.delenv(sc.ENV_VAR)
    assert isinstance(sc.vehicle_calls(traci), sc.PythonCalls)


#: a process that binds the loop, then uses libraries that ship their own copies of
#: libraries _libsumo.so also holds (GEOS in shapely, PROJ in pyproj)
AFTER_BINDING = """
import libsumo
from sumo_mobility.simulation import sumo_calls as sc
module, why = sc.compiled_module(libsumo)
assert module is not None, why
import pyproj, shapely
print(round(shapely.linestrings([[0, 0], [3, 4]]).length, 6))
print(round(pyproj.Transformer.from_crs(4326, 25832, always_xy=True).transform(12.5, 55.7)[0]))
"""


def test_binding_the_loop_leaves_other_libraries_alone():
    """libsumo's symbols stay local to it: made global, shapely's next call crashed."""
    _compiled_or_skip()
    run = subprocess.run([sys.executable, "-c", AFTER_BINDING], capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, (run.returncode, run.stderr[-2000:])
    length, easting = run.stdout.split()
    assert float(length) == 5.0
    assert 700_000 < int(easting) < 730_000  # Copenhagen in UTM zone 32N


def test_without_the_extension_the_calls_come_from_python(monkeypatch):
    """As on a machine with no C++ compiler, where the install leaves the extension out."""
    import sumo_mobility.simulation as package
    monkeypatch.setitem(sys.modules, "sumo_mobility.simulation._sumo_calls", None)
    monkeypatch.delattr(package, "_sumo_calls", raising=False)  # imported already: forgotten
    monkeypatch.delenv(sc.ENV_VAR, raising=False)
    module, why = sc.compiled_module(libsumo)
    assert module is None and "_sumo_calls" in why
    assert isinstance(sc.vehicle_calls(libsumo), sc.PythonCalls)
    monkeypatch.setenv(sc.ENV_VAR, "compiled")
    with pytest.raises(SimulationError, match=r"reinstall the package"):
        sc.vehicle_calls(libsumo)


def _run(s, monkeypatch, choice: str):
    monkeypatch.setenv(sc.ENV_VAR, choice)
    result = simulation.run(s, None)
    assert result.stats.versions["controller_calls"] == choice
    return result


#: the urban corridor's first 15 minutes: queues at its signals, corridor traversals done
CORRIDOR_END = ("sumo.end_s", 900)


@pytest.mark.parametrize("name, changes", [
    ("paper_track.toml", []),  # the paper's readings: setSpeed
    # setSpeed, signals, corridors
    ("urban_corridor.toml", [("vehicle.preset", "paper"), CORRIDOR_END]),
    # the physical mode: setSpeedFactor on entering an edge
    ("urban_corridor.toml", [CORRIDOR_END]),
])
def test_a_run_is_the_same_bit_for_bit_either_way(monkeypatch, name, changes):
    _compiled_or_skip()
    s = scenario.load(REPO / "scenarios" / name, changes)
    python, compiled = _run(s, monkeypatch, "python"), _run(s, monkeypatch, "compiled")
    assert len(python.travel_times) > 0
    pd.testing.assert_frame_equal(python.travel_times, compiled.travel_times, check_exact=True)
    pd.testing.assert_frame_equal(python.corridor_summary, compiled.corridor_summary,
                                  check_exact=True)
    assert python.tables.keys() == compiled.tables.keys()
    for key, table in python.tables.items():
        pd.testing.assert_frame_equal(table, compiled.tables[key], check_exact=True)
    assert python.stats.commands_sent == compiled.stats.commands_sent > 0


def test_a_bad_choice_in_the_environment_is_one_line_from_the_cli(tmp_path):
    from sumo_mobility import cli
    env = {**os.environ, sc.ENV_VAR: "fast"}
    run = subprocess.run([sys.executable, "-m", "sumo_mobility.cli", "run",
                          str(REPO / "scenarios" / "paper_track.toml"), "--out",
                          str(tmp_path / "out"), "--rerun", "off", "--no-progress"],
                         capture_output=True, text=True, env=env, timeout=300)
    assert run.returncode == cli.EXIT_BAD_INPUT, run.stderr
    assert "Traceback" not in run.stderr
    assert "SUMO_MOBILITY_CALLS='fast'" in run.stderr and "auto" in run.stderr
    assert not (tmp_path / "out" / "travel_times.csv").exists()

