"""Each stage of the controller's step, tested alone on a real run (libsumo).

The stages are those of ``simulation/controller.py``: arrivals and departures, SUMO's speeds,
the edge and IRI under each vehicle, the pedal, the batched model step, the commands.  A run
of the urban corridor under the paper's readings (driver pedal, signals that hold vehicles)
is observed through the session's observer hook, and each stage is checked against SUMO or
against the model layer's own functions.
"""

from __future__ import annotations

import os

import numpy as np
import pytest
from conftest import REPO

from sumo_mobility import scenario, simulation
from sumo_mobility.model.driver import driver_pedal
from sumo_mobility.model.mobility import SPEED
from sumo_mobility.scenario import with_changes
from sumo_mobility.simulation import controller as ctl_mod
from sumo_mobility.simulation.fleet import PAPER

pytestmark = pytest.mark.sumo

#: the run is observed from this time on, when the corridor is busy and signals hold queues [s]
OBSERVE_FROM_S = 300.0
END_S = 420.0


@pytest.fixture(scope="module")
def observed():
    s = scenario.load(REPO / "scenarios" / "urban_corridor.toml",
                      [("vehicle.preset", "paper"), ("vehicle.types.truck.preset", "paper")])
    s = with_changes(s, end_s=END_S)
    session = simulation.Session(s, None)
    snaps = []

    def observe(t, fleet, commands):
        if t < OBSERVE_FROM_S or len(fleet) < 10:
            return
        V = session.lib.vehicle
        snaps.append({
            "t": t, "ids": list(fleet.ids),
            "sumo_speed": np.array([V.getSpeed(v) for v in fleet.ids]),
            "road": [V.getRoadID(v) for v in fleet.ids],
            "v_prev": fleet.v_prev.copy(), "v_sent": fleet.v_sent.copy(),
            "edge": fleet.edge.copy(), "mode": fleet.mode.copy(),
            "commands": commands})

    session.add_observer(observe)
    session.start()
    try:
        while not session.done():
            session.step()
            if snaps and snaps[-1]["t"] >= END_S - 2 * s.step_length_s:
                break
        ctl = session.ctl
        f = ctl.fleet
        rows = np.flatnonzero(f.mode == PAPER)
        before = {k: v.copy() for k, v in f.cols.items()}
        stage = {"rows": rows, "before": before, "edge": before["edge"][rows],
                 "iri": ctl.net.iri[before["edge"][rows]]}
        # the paper stage once more on this state, as SUMO showed it and as if SUMO had held
        # every vehicle to half its speed; the fleet is put back as it was after each
        for case, speeds in (("sumo", before["v_prev"]), ("held", 0.5 * before["v_prev"])):
            which, cmd = ctl.paper_model(rows, speeds.copy())
            stage[case] = {"speeds": speeds, "which": which, "cmd": cmd, "z": f.z[rows].copy(),
                           "pedal": f.pedal[rows].copy(), "ft": f.ft[rows].copy()}
            for k, v in before.items():
                setattr(f, k, v)
        yield session, snaps, stage
    finally:
        session.close()


def test_sumo_speeds_are_what_sumo_reports(observed):
    _, snaps, _ = observed
    assert len(snaps) > 50
    for snap in snaps:
        np.testing.assert_array_equal(snap["v_prev"], snap["sumo_speed"])


def test_the_edge_under_each_vehicle_is_sumos(observed):
    """On a normal edge (not inside a junction), the tracked edge is SUMO's road."""
    session, snaps, _ = observed
    names = session.net.edges["edge_id"].to_numpy()
    checked = 0
    for snap in snaps:
        for road, e in zip(snap["road"], snap["edge"]):
            if not road.startswith(":"):
                assert names[e] == road
                checked += 1
    assert checked > 500


def test_the_iri_under_each_vehicle_is_its_edges(observed):
    session, _, stage = observed
    names = session.net.edges["edge_id"].to_numpy()[stage["edge"]]
    np.testing.assert_array_equal(stage["iri"], session.iri.loc[names].to_numpy())
    assert len(set(stage["iri"])) > 1  # the corridor's segments differ in condition


@pytest.mark.parametrize("case", ["sumo", "held"])
def test_the_paper_stage_is_the_model_layers_bit_for_bit(observed, case):
    """On a real run's fleet: SUMO's speed where it held a vehicle (stepper.correct_speed),
    the driver's pedal (driver.driver_pedal on the bank's levels), one exact step
    (stepper.step), the speed command, composed with numpy, give the compiled stage's
    values exactly; only changed commands are sent."""
    from test_step_kernels import numpy_paper_stage
    session, _, stage = observed
    ctl, s = session.ctl, session.s
    got, rows = stage[case], stage["rows"]
    c = dict(stage["before"], speeds=got["speeds"], net_speed=ctl.net.speed)
    z, pedal, engine, cmd, send = numpy_paper_stage(
        c, rows, ctl.bank, ctl.ff, ctl.net.iri, ctl.net.iri_level, True, ctl.ballistic,
        ctl.dt, s.driver_gain_N_per_m_s, s.pedal_max_N)
    np.testing.assert_array_equal(got["z"], z)
    np.testing.assert_array_equal(got["pedal"], pedal)
    np.testing.assert_array_equal(got["ft"], ctl.ft_gain[c["model"][rows]] * engine)
    np.testing.assert_array_equal(got["which"], rows[send])
    np.testing.assert_array_equal(got["cmd"], cmd[send])
    held = np.abs(got["speeds"][rows] - c["v_sent"][rows]) > ctl_mod.HELD_TOLERANCE_M_S
    assert held.sum() > (5 if case == "held" else -1)
    assert len(rows) > 10


def test_the_driver_pedal_is_the_model_layers_on_the_banks_levels(observed):
    """The pedal held is a level of the bank, within half a level of driver_pedal's."""
    session, _, stage = observed
    ctl, s = session.ctl, session.s
    b, rows, edge = stage["before"], stage["rows"], stage["edge"]
    v = b["v_prev"][rows]
    z_speed = np.where(np.abs(v - b["v_sent"][rows]) > ctl_mod.HELD_TOLERANCE_M_S, v,
                       b["z"][rows][:, SPEED])  # the model's speed after SUMO's hold
    v_des = np.minimum(b["v_max"][rows], b["speed_factor"][rows] * ctl.net.speed[edge])
    want = driver_pedal(v_des, z_speed, stage["iri"], ctl.ff[b["model"][rows]],
                        s.driver_gain_N_per_m_s, s.pedal_max_N)
    got = stage["sumo"]["pedal"]
    assert np.isin(got, ctl.bank.pedal_levels).all()
    assert np.all(np.abs(got - want) <= ctl_mod.DRIVER_PEDAL_STEP_N / 2 + 1e-9)
    assert np.all((got >= 0) & (got <= s.pedal_max_N))


def test_only_changed_commands_are_sent(observed):
    """A command is sent where it changed: every one sent differs from the last sent."""
    _, snaps, _ = observed
    sent = 0
    for before, after in zip(snaps, snaps[1:]):
        last = dict(zip(before["ids"], before["v_sent"]))
        for vid, value in after["commands"].speed.items():
            sent += 1
            if vid in last and np.isfinite(last[vid]):
                assert abs(value - last[vid]) > ctl_mod.COMMAND_TOLERANCE_M_S
    assert sent > 100


def _fleet_or_skip(native: bool):
    from sumo_mobility.simulation import fleet
    if native and fleet._fleet_rows is None:
        # CI installs a compiler with the project: there the extension must be built
        assert os.environ.get("CI") != "true", "under CI=true _fleet_rows must be built"
        pytest.skip("the extension _fleet_rows is not built here; with a C++ compiler, "
                    "reinstall the package (python -m pip install -e .)")
    return fleet.Fleet(native=native)


@pytest.mark.parametrize("native", [True, False], ids=["compiled", "python"])
def test_the_fleet_blocks_behave_as_plain_arrays(native):
    """The fleet's preallocated blocks hold what per-column arrays would, through random
    departures and arrivals (few and many at once), in the same row order, with its rows
    found and dropped by the extension or in Python."""
    from sumo_mobility.simulation.fleet import COLUMNS
    rng = np.random.default_rng(5)
    f, ref, ids_ref, count = _fleet_or_skip(native), {k: np.zeros((0,) + s, d)
                                                      for k, (d, s) in COLUMNS.items()}, [], 0
    assert f.kind == ("compiled" if native else "python")
    for _ in range(120):
        k = int(rng.integers(0, 40))
        ids = [f"v{count + i}" for i in range(k)]
        count += k
        vals = {c: (rng.random((k,) + s) * 10).astype(d) for c, (d, s) in COLUMNS.items()}
        f.append(ids, **vals)
        ids_ref += ids
        ref = {c: np.concatenate([ref[c], vals[c]]) for c in ref}
        if len(f):
            mask = np.ones(len(f), bool)
            mask[rng.choice(len(f), min(int(rng.choice([0, 1, 3, 20, 70])), len(f)),
                            replace=False)] = False
            if rng.random() < 0.5:
                f.keep(mask)
            else:  # as the arrivals do: the rows of their ids, a list
                f.drop(f.rows_of(tuple(v for v, m in zip(f.ids, mask) if not m)))
            ids_ref = [v for v, m in zip(ids_ref, mask) if m]
            ref = {c: a[mask] for c, a in ref.items()}
        assert f.ids == ids_ref
        for c in ref:
            np.testing.assert_array_equal(getattr(f, c), ref[c])
        some = [ids_ref[i] for i in rng.choice(len(ids_ref), min(5, len(ids_ref)),
                                               replace=False)]
        assert f.rows_of(some + ["not running"]) == sorted(ids_ref.index(v) for v in some)
        assert sorted(f._serial_of) == sorted(ids_ref)
    f.odo += 1.0
    np.testing.assert_array_equal(f.odo, ref["odo"] + 1.0)
    f.odo = ref["odo"] * 2
    np.testing.assert_array_equal(f.odo, ref["odo"] * 2)


@pytest.mark.parametrize("gone, match", [([3, 1], "sorted"), ([1, 1], "distinct"),
                                         ([0, 9], "below 6"), ([-1], "below 6")])
def test_the_extension_refuses_rows_out_of_order_and_drops_nothing(gone, match):
    """Rows to drop that aren't sorted, distinct rows of the fleet are refused before
    anything changes: the lists, the dict and the blocks stay whole."""
    from sumo_mobility.simulation.fleet import COLUMNS
    f = _fleet_or_skip(True)
    ids = [f"v{i}" for i in range(6)]
    f.append(ids, **{c: np.arange(6 * int(np.prod(s, dtype=int))).reshape((6,) + s).astype(d)
                     for c, (d, s) in COLUMNS.items()})
    before = {c: getattr(f, c).copy() for c in COLUMNS}
    with pytest.raises(ValueError, match=match):
        f.drop(gone)
    assert f.ids == ids and len(f) == 6 and f.rows_of(ids) == list(range(6))
    for c in COLUMNS:
        np.testing.assert_array_equal(getattr(f, c), before[c])


def test_the_extension_refuses_a_block_too_small():
    f = _fleet_or_skip(True)
    with pytest.raises(ValueError, match="room for 3 vehicles"):
        f._native.drop(["a", "b", "c"], [0, 1, 2], {"a": 0, "b": 1, "c": 2}, [1], 3,
                       np.zeros((2, 4)), [])


def test_one_physical_model_as_scalars_is_the_gather_bit_for_bit():
    """With one physical model, the controller passes its parameters as scalars: the road
    load, the energy and the speed factors come out the same, bit for bit, as gathered."""
    from sumo_mobility.model import presets
    from sumo_mobility.model import roadload as rl
    road = rl.RoadArrays.of([presets.get("physical", "car").road])
    rng = np.random.default_rng(2)
    n = 5000
    v0, v1 = rng.uniform(0, 30, n), rng.uniform(0, 30, n)
    dx, iri, grade = 0.5 * (v0 + v1), rng.uniform(0, 12, n), rng.uniform(-0.08, 0.08, n)
    gathered, scalars = road.take(np.zeros(n, int)), ctl_mod._OneRoad(road, 0)
    for a, b in zip(rl.tractive_energy_J(gathered, v0, v1, dx, iri, grade, 1.0),
                    rl.tractive_energy_J(scalars, v0, v1, dx, iri, grade, 1.0)):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(rl.fuel_l(gathered, dx), rl.fuel_l(scalars, dx))
    np.testing.assert_array_equal(rl.desired_speed_factor(gathered, iri, v1, 1.0),
                                  rl.desired_speed_factor(scalars.take(None), iri, v1, 1.0))
    np.testing.assert_array_equal(rl.top_speed_m_s(gathered, iri, grade, 1.0),
                                  rl.top_speed_m_s(scalars, iri, grade, 1.0))


def test_the_per_vehicle_calls_are_libsumos_own(observed):
    """The controller's per-vehicle calls go straight to libsumo: from its C++ loop where
    that is built, else through libsumo's SWIG functions (the Python wrappers only
    forward)."""
    session, _, _ = observed
    import libsumo

    from sumo_mobility.simulation import sumo_calls
    calls = session.ctl.calls
    module, _ = sumo_calls.compiled_module(libsumo)
    assert calls.kind == ("compiled" if module is not None else "python")
    python = sumo_calls.PythonCalls(libsumo)
    assert python._get_speed is libsumo._libsumo.vehicle_getSpeed
    assert python._set["speed"] is libsumo._libsumo.vehicle_setSpeed
