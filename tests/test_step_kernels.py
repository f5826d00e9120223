"""The compiled stages against the model layer's numpy functions, bit for bit.

``simulation/step_kernels.py`` redoes, one vehicle at a time, the arithmetic of
stepper.correct_speed, driver.driver_pedal, DiscreteBank.pedal_index, stepper.step,
roadload.step_energy_J, roadload.fuel_l and roadload.speed_factor_of.  A run's results stay
the same only if every value does: each kernel is run here on random fleets (several models,
IRI levels and pedal grids, vehicles SUMO held, none commanded yet, standing ones) and
compared with those functions composed as the controller composed them before, with
``assert_array_equal``.
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_mobility.model import presets
from sumo_mobility.model import roadload as rl
from sumo_mobility.model.driver import driver_pedal, feedforward_gain
from sumo_mobility.model.mobility import ENGINE, POS, SPEED
from sumo_mobility.model.stepper import DiscreteBank, correct_speed, step
from sumo_mobility.simulation import step_kernels as sk

N_EDGES = 40
DT = 1.0


def _fleet(rng, n, n_models):
    """Random fleet columns and network arrays, as the controller holds them."""
    return {
        "z": rng.uniform(0, 1, (n, 6)) * np.array([5.0, 50.0, 900.0, 400.0, 20.0, 2.0]),
        "speeds": np.where(rng.random(n) < 0.1, 0.0, rng.uniform(0, 25, n)),
        "odo": rng.uniform(0, 800, n),
        "v_sent": np.where(rng.random(n) < 0.15, np.nan, rng.uniform(0, 25, n)),
        "v_prev": rng.uniform(0, 25, n),
        "v_max": rng.choice([13.9, 33.3, 55.0], n),
        "speed_factor": rng.uniform(0.8, 1.2, n),
        "edge": rng.integers(0, N_EDGES, n),
        "model": rng.integers(0, n_models, n),
        "pedal": rng.uniform(0, 3000, n),
        "net_speed": rng.uniform(8, 30, N_EDGES),
    }


def _bank(n_models, driver, iri):
    names = ["paper", "settling47"][:n_models]
    models = [presets.get(name) for name in names]
    levels = np.arange(0.0, 4001.0) if driver else np.array([0.0, 850.0, 1500.5, 2900.0])
    return models, DiscreteBank.build(models, iri, levels, DT)


def numpy_paper_stage(c, rows, bank, ff, iri, iri_level, driver, ballistic, dt=DT,
                      gain_N_per_m_s=200.0, max_N=4000.0):
    """The paper stage as the controller computed it with numpy, from the model layer's
    functions: (states, pedal, engine speed, command of each of ``rows``; the positions
    among them whose command changed).  ``c``: the fleet's columns (``speeds``: SUMO's)."""
    z, v = c["z"][rows].copy(), c["speeds"][rows]
    held = np.abs(v - c["v_sent"][rows]) > 1e-6
    correct_speed(z, held, v[held], np.maximum((v[held] - c["v_prev"][rows][held]) / dt, 0.0))
    odo = c["odo"][rows]
    z[:, POS] = odo
    edge, model = c["edge"][rows], c["model"][rows]
    if driver:
        v_des = np.minimum(c["v_max"][rows], c["speed_factor"][rows] * c["net_speed"][edge])
        pedal = driver_pedal(v_des, z[:, SPEED], iri[edge], ff[model], gain_N_per_m_s, max_N)
        pidx = bank.pedal_index(pedal)
        pedal = bank.pedal_levels[pidx]
    else:
        pedal = c["pedal"][rows]
        pidx = bank.pedal_index(pedal)
    z_new = step(bank, z, bank.index(model, iri_level[edge], pidx), pedal)
    dx = z_new[:, POS] - odo
    cmd = np.maximum((2.0 * dx / dt - v) if ballistic else dx / dt, 0.0)
    send = np.flatnonzero(~(np.abs(cmd - c["v_sent"][rows]) <= 1e-4))
    return z_new, pedal, z_new[:, ENGINE], cmd, send


@pytest.mark.parametrize("n_models", [1, 2])
@pytest.mark.parametrize("driver", [True, False], ids=["driver", "constant"])
@pytest.mark.parametrize("ballistic", [False, True], ids=["euler", "ballistic"])
@pytest.mark.parametrize("some_rows", [False, True], ids=["all", "some"])
def test_the_paper_stage_is_the_model_layers(n_models, driver, ballistic, some_rows):
    rng = np.random.default_rng(7 + n_models + 2 * driver + 4 * ballistic)
    n = 700
    iri = rng.choice([1.0, 2.5, 6.0], N_EDGES)
    models, bank = _bank(n_models, driver, iri)
    iri_level = bank.iri_index(iri)
    c = _fleet(rng, n, n_models)
    if not driver:  # a type's constant pedal is one of the bank's levels
        c["pedal"] = rng.choice(bank.pedal_levels, n)
    rows = np.sort(rng.choice(n, n // 3, replace=False)) if some_rows else np.arange(n)
    # a third with a command just sent that is within tolerance of this step's: not sent
    ff = np.array([feedforward_gain(p) for p in models])
    cmd0 = numpy_paper_stage(c, rows, bank, ff, iri, iri_level, driver, ballistic)[3]
    same = rng.random(rows.size) < 0.3
    c["v_sent"][rows[same]] = cmd0[same] + 5e-5
    want_z, want_pedal, engine, want_cmd, want_send = numpy_paper_stage(
        c, rows, bank, ff, iri, iri_level, driver, ballistic)
    ft_gain = rng.uniform(1, 3, n_models)
    z, pedal, ft = c["z"].copy(), c["pedal"].copy(), np.zeros(n)
    which, cmd = sk.paper_stage(
        rows, z, c["speeds"], c["odo"], c["v_sent"], c["v_prev"], c["v_max"],
        c["speed_factor"], c["edge"], c["model"], pedal, ft, c["net_speed"], iri, iri_level,
        ff, ft_gain, bank.phi, bank.gamma,
        bank.pedal_levels, bank._unit_grid, bank.iri_levels.size, driver, 200.0, 4000.0, DT,
        ballistic, 1e-6, 1e-4)
    np.testing.assert_array_equal(z[rows], want_z)
    np.testing.assert_array_equal(pedal[rows], want_pedal)
    np.testing.assert_array_equal(ft[rows], ft_gain[c["model"][rows]] * engine)
    np.testing.assert_array_equal(which, rows[want_send])
    np.testing.assert_array_equal(cmd, want_cmd[want_send])
    others = np.setdiff1d(np.arange(n), rows)
    np.testing.assert_array_equal(z[others], c["z"][others])  # rows not asked: untouched
    assert 0 < which.size < rows.size


def test_the_pedal_level_is_the_banks_nearest():
    """DiscreteBank.pedal_index one force at a time: a unit grid, an uneven grid with ties
    halfway, one level; forces beyond the ends."""
    rng = np.random.default_rng(3)
    x = np.concatenate([rng.uniform(-50, 4100, 400), [0.5, 1.5, 2.5, 425.0, 1175.25]])
    for levels in (np.arange(0.0, 4001.0), np.array([0.0, 850.0, 1500.5, 2900.0]),
                   np.array([1200.0])):
        bank = DiscreteBank.build([presets.get("paper")], [1.0], levels, DT)
        got = [sk.nearest_level(bank.pedal_levels, bank._unit_grid, v) for v in x]
        np.testing.assert_array_equal(got, bank.pedal_index(x))


@pytest.mark.parametrize("ballistic", [False, True])
def test_the_speed_command_covers_the_models_distance(ballistic):
    """SUMO's position update with the command covers the model's distance over the step."""
    rng = np.random.default_rng(3)
    v, dx = rng.uniform(0, 20, 50), rng.uniform(0, 25, 50)
    cmd = np.array([sk.speed_command(d, u, DT, ballistic) for d, u in zip(dx, v)])
    covered = (0.5 * (v + cmd) if ballistic else cmd) * DT
    ok = cmd > 0
    np.testing.assert_allclose(covered[ok], dx[ok], rtol=1e-12)
    assert np.all(cmd >= 0) and ok.sum() > 20


def _physical(rng, n_models):
    names = ["physical_car", "physical_heavy_truck"][:n_models]
    models = [presets.get(name) for name in names]
    return models, rl.RoadArrays.of([p.road for p in models])


@pytest.mark.parametrize("n_models", [1, 2])
def test_the_energy_booking_is_the_road_loads(n_models):
    """roadload.step_energy_J and fuel_l, booked with np.add.at in the vehicles' order, and
    the pedal whose steady force the step's is."""
    rng = np.random.default_rng(11 + n_models)
    n, n_cls = 900, 4
    models, road = _physical(rng, n_models)
    iri, grade = rng.uniform(0.5, 9, N_EDGES), rng.uniform(-0.06, 0.06, N_EDGES)
    terms = [rl.load_terms(rl.RoadArrays.of([p.road]).take(np.zeros(N_EDGES, int)), iri,
                           grade, 1.0) for p in models]
    a, b, k = (np.array([t[j] for t in terms]) for j in range(3))
    c = _fleet(rng, n, n_models)
    moved = np.where(rng.random(n) < 0.1, 0.0, c["speeds"] * DT)  # standing ones too
    rows = np.sort(rng.choice(n, 2 * n // 3, replace=False))
    cls, gain = rng.integers(0, n_cls, n_models), rng.uniform(1, 5, n_models)
    per_l = road.powertrain_efficiency * road.fuel_lhv_MJ_per_l * 1e6
    acc = [np.zeros(N_EDGES * n_cls) for _ in range(5)]
    ft, pedal = np.zeros(n), np.zeros(n)
    sk.book_energy(rows, c["speeds"], moved, c["v_prev"], c["edge"], c["model"], a, b, k,
                   road.mass_kg, road.crr_per_iri, road.crr_v2_per_iri_s2_m2, per_l, gain,
                   cls, n_cls, DT, 4000.0, *acc, ft, pedal)
    m, e = c["model"][rows], c["edge"][rows]
    mine = road.take(m)
    force, work, rough = rl.step_energy_J(mine, (a[m, e], b[m, e], k[m, e]), c["v_prev"][rows],
                                          c["speeds"][rows], moved[rows])
    key = e * n_cls + cls[m]
    want = [np.zeros(N_EDGES * n_cls) for _ in range(5)]
    for w, x in zip(want, (moved[rows], np.full(rows.size, DT), work, rough,
                           rl.fuel_l(mine, work))):
        np.add.at(w, key, x)
    for got, w in zip(acc, want):
        np.testing.assert_array_equal(got, w)
    np.testing.assert_array_equal(ft[rows], force)
    np.testing.assert_array_equal(pedal[rows], np.clip(force / gain[m], 0.0, 4000.0))
    assert (force < 0).any() and (force > 0).any() and (rough > 0).any()


@pytest.mark.parametrize("n_models", [1, 2])
def test_the_speed_factor_on_entering_an_edge_is_the_field_rules(n_models):
    """roadload.speed_factor_of and the top speed, for the vehicles whose edge changed."""
    rng = np.random.default_rng(5 + n_models)
    n = 800
    models, road = _physical(rng, n_models)
    iri, grade = rng.uniform(0.5, 12, N_EDGES), rng.uniform(-0.12, 0.12, N_EDGES)
    one = [rl.RoadArrays.of([p.road]).take(np.zeros(N_EDGES, int)) for p in models]
    rougher, field, vrough = (np.array(t) for t in zip(*(rl.speed_terms(p, iri, 1.0)
                                                        for p in one)))
    top = np.array([rl.top_speed_m_s(p, iri, grade, 1.0) for p in one])
    c = _fleet(rng, n, n_models)
    sf_edge = np.where(rng.random(n) < 0.5, c["edge"], -1)
    sf_sent = np.where(rng.random(n) < 0.4, np.nan, rng.uniform(0.5, 1.2, n))
    rows = np.arange(n)
    # as send_speed_factors computed it with numpy
    new = np.flatnonzero(sf_edge != c["edge"])
    e, m = c["edge"][new], c["model"][new]
    lane, sf0 = c["net_speed"][e], c["speed_factor"][new]
    v_base = np.minimum(c["v_max"][new], lane * sf0)
    v_des = np.minimum(v_base * rl.speed_factor_of((rougher[m, e], field[m, e], vrough[m, e]),
                                                   v_base), top[m, e])
    sf = np.where(v_des < v_base, v_des / lane, sf0)
    now = np.where(np.isnan(sf_sent[new]), sf0, sf_sent[new])
    send = np.flatnonzero(np.abs(sf - now) > 1e-9)
    got_edge = sf_edge.copy()
    which, value = sk.entering_speed_factors(rows, c["edge"], got_edge, c["speed_factor"],
                                             sf_sent, c["v_max"], c["model"], c["net_speed"],
                                             rougher, field, vrough, top, 1e-9)
    np.testing.assert_array_equal(which, new[send])
    np.testing.assert_array_equal(value, sf[send])
    np.testing.assert_array_equal(got_edge, c["edge"])  # every edge now chosen for
    assert 0 < which.size < new.size


def test_the_edge_tracking_loops_are_the_numpy_rules():
    """Stage 3's loops: who is past its edge's end (and just got there, on a corridor's
    route), whose route index SUMO moved on, and where those entered their new edge."""
    rng = np.random.default_rng(9)
    n = 1000
    odo, end = rng.uniform(0, 100, n), rng.uniform(0, 100, n)
    at = rng.random(n) < 0.05
    end[at] = odo[at]  # exactly at the end counts as past it
    polling, corridors = rng.random(n) < 0.5, rng.random(n) < 0.3
    poll_want = np.flatnonzero(odo >= end)
    fresh = poll_want[~polling[poll_want]]
    crossed_want = fresh[corridors[fresh]]
    polling_want = polling.copy()
    polling_want[fresh] = True
    got_polling = polling.copy()
    poll, crossed = sk.past_edge_end(odo, end, got_polling, corridors)
    np.testing.assert_array_equal(poll, poll_want)
    np.testing.assert_array_equal(crossed, crossed_want)
    np.testing.assert_array_equal(got_polling, polling_want)
    assert crossed.size and fresh.size > crossed.size

    route_index = rng.integers(0, 8, n)
    r1 = route_index[poll] + rng.choice([-1, 0, 1, 2], poll.size)
    r1[rng.random(poll.size) < 0.1] = -1
    on_want = np.flatnonzero((r1 != route_index[poll]) & (r1 >= 0))
    on, rows, r1_on = sk.moved_on(poll, r1, route_index)
    np.testing.assert_array_equal(on, on_want)
    np.testing.assert_array_equal(rows, poll[on_want])
    np.testing.assert_array_equal(r1_on, r1[on_want])

    r1 = r1_on
    edge, pos, lane_len = rng.integers(0, 50, on.size), rng.uniform(0, 5, on.size), \
        rng.uniform(5, 200, on.size)
    cols = {"route_index": route_index.copy(), "edge": rng.integers(0, 50, n),
            "entry_odo": rng.uniform(0, 9, n), "end_odo": end.copy(), "polling": polling_want}
    want = {k: v.copy() for k, v in cols.items()}
    entry_want = odo[rows] - pos
    r0_want = want["route_index"][rows].copy()
    want["route_index"][rows], want["edge"][rows] = r1, edge
    want["entry_odo"][rows], want["end_odo"][rows] = entry_want, entry_want + lane_len
    want["polling"][rows] = False
    k, r0, entry = sk.enter_edges(rows, r1, edge, pos, lane_len, odo, corridors,
                                  cols["route_index"], cols["edge"], cols["entry_odo"],
                                  cols["end_odo"], cols["polling"])
    for name in cols:
        np.testing.assert_array_equal(cols[name], want[name])
    np.testing.assert_array_equal(r0, r0_want)
    np.testing.assert_array_equal(entry, entry_want)
    np.testing.assert_array_equal(k, np.flatnonzero(corridors[rows]))
    assert 0 < k.size < rows.size


@pytest.mark.parametrize("ballistic", [False, True])
def test_the_odometers_advance_by_sumos_position_update(ballistic):
    """Stage 2's loop: the distance of SUMO's position update (the speed after the step, or
    the mean of the speeds either side under ballistic update), as numpy computes it, and
    the odometers before and after, bit for bit."""
    rng = np.random.default_rng(5)
    speeds, v_prev, odo = rng.uniform(0, 30, 500), rng.uniform(0, 30, 500), rng.uniform(0, 9e3, 500)
    dt = 0.1  # not 1: the step length must count
    want = (0.5 * (speeds + v_prev) if ballistic else speeds) * dt
    got_odo = odo.copy()
    moved, odo0 = sk.odometers(speeds, v_prev, got_odo, dt, ballistic)
    np.testing.assert_array_equal(moved, want)
    np.testing.assert_array_equal(odo0, odo)
    np.testing.assert_array_equal(got_odo, odo + want)


@pytest.mark.parametrize("n_gone", [1, 3, 40, 1000])
def test_the_compaction_is_the_numpy_rule(n_gone):
    """Stage 1's loop: the fleet's blocks lose the rows gone, the others keeping their
    order."""
    rng = np.random.default_rng(n_gone)
    n = 1000
    rows = np.sort(rng.choice(n, n_gone, replace=False))
    cap = n + 7  # the blocks have spare rows beyond the fleet's
    z, floats = rng.random((cap, 6)), rng.random((4, cap))
    ints, bools = rng.integers(0, 99, (3, cap)), rng.random((2, cap)) < 0.5
    keep = np.delete(np.arange(n), rows)
    want = [z[keep], floats[:, keep], ints[:, keep], bools[:, keep]]
    sk.compact_rows(z, floats, ints, bools, rows, n)
    m = n - n_gone
    for got, w in zip([z[:m], floats[:, :m], ints[:, :m], bools[:, :m]], want):
        np.testing.assert_array_equal(got, w)


WARM_CHECK = """
import json, sys
from sumo_mobility import scenario, simulation
from sumo_mobility.scenario import with_changes
from sumo_mobility.simulation import step_kernels as sk
sk.warm()
kernels = [n for n in dir(sk) if hasattr(getattr(sk, n), "signatures")]
def count():
    return {n: len(getattr(sk, n).signatures) for n in kernels}
warm = count()
for name, changes in json.loads(sys.argv[1]):
    s = with_changes(scenario.load(name, changes), end_s=300)
    session = simulation.Session(s, None, write=False)
    session.start()
    session.run_to_end(False)
    session.close()
print(json.dumps([warm, count()]))
"""


@pytest.mark.sumo
def test_warm_compiles_every_signature_a_run_uses():
    """The fork server's warm-up covers the types runs pass (a kernel called with another,
    a read-only array say, would be loaded from the cache again in every forked run: about
    20 ms each); in a fresh process, runs of both modes with corridors add no signature."""
    import json
    import subprocess
    import sys

    from conftest import REPO
    runs = [(str(REPO / "scenarios" / "paper_track.toml"), []),
            (str(REPO / "scenarios" / "urban_corridor.toml"), []),
            (str(REPO / "scenarios" / "urban_corridor.toml"), [["vehicle.preset", "paper"]])]
    out = subprocess.run([sys.executable, "-c", WARM_CHECK, json.dumps(runs)], cwd=REPO,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    warm, after = json.loads(out.stdout.strip().splitlines()[-1])
    assert after == warm
    called = ("paper_stage", "physical_stage", "odometers",
              "past_edge_end", "moved_on", "enter_edges", "compact_rows")
    assert [warm[n] for n in called] == [1] * len(called)
    assert max(warm.values()) == 1
