"""The controller's per-vehicle arithmetic, compiled: stages 1–6 as a few loops.

Why compiled: SUMO's step between two of ours evicts our code from this machine's caches,
and every distinct numpy call pays for it again, about 10 µs each (``python
bench/cold_after_step.py``: 16 small calls take 187 µs straight after SUMO's step and 34 µs
when run again; on other arrays, with the code warm and the data cold, 35 µs).  Written
with numpy, the paper stage made about 50 numpy calls a step and the physical stage about 35
(counted in the code these loops replace): at 1,000 vehicles, a large part of what the
controller added beyond its calls into SUMO.  One compiled loop per stage pays it once.
Stage 1 has one loop (the fleet's blocks close the arrivals' gaps).  Where the C++ loop of
``sumo_calls`` is built, it also does stage 2 and stage 3's first look (the odometers, who is
past its edge's end, whose route index moved on) beside its getters; the calls from Python
use three loops here for them (:func:`odometers`, :func:`past_edge_end`, :func:`moved_on`),
with the same arithmetic.  Then one loop dates where the movers entered their new edge.

Each kernel does exactly the arithmetic of the numpy functions it replaces, in the same
order (so the same values, bit for bit; ``tests/test_step_kernels.py`` checks each against
them): :func:`stepper.correct_speed`, :func:`driver.driver_pedal`,
:meth:`DiscreteBank.pedal_index`, :func:`stepper.step` (``einsum`` sums a row's six products
as ((p0 + p2) + p4) + ((p1 + p3) + p5)), :func:`roadload.step_energy_J`,
:func:`roadload.fuel_l`, :func:`roadload.speed_factor_of`.  numpy's ``minimum``, ``maximum``
and ``clip`` keep a NaN; :func:`_min` and :func:`_max` do too.

The kernels are compiled once per machine and cached beside this file (numba's
``cache=True``); a batch's fork server compiles them before its first fork (:func:`warm`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: below this a step's distance counts as none (roadload's _TINY) [m]
_TINY = 1e-12
#: the state columns (mobility.STATES): rack, rack rate, engine, position, speed, accel
_ENGINE, _POS, _SPEED, _ACCEL = 2, 3, 4, 5


@njit(cache=True, inline="always")
def _max(a, b):
    """np.maximum of two floats: a NaN wins."""
    if a != a:
        return a
    return a if a >= b else b


@njit(cache=True, inline="always")
def _min(a, b):
    """np.minimum of two floats: a NaN wins."""
    if a != a:
        return a
    return a if a <= b else b


@njit(cache=True, inline="always")
def nearest_level(levels, unit_grid, x):
    """The index of the pedal level nearest to a force [N] (DiscreteBank.pedal_index)."""
    top = levels.size - 1
    if unit_grid:  # levels 0, 1, …, N: the rounded force, clipped
        r = _min(_max(np.rint(x), 0.0), float(top))
        return np.int64(r)
    if top == 0:
        return np.int64(0)
    hi = np.searchsorted(levels, x)  # side="left", as numpy's
    hi = min(max(hi, 1), max(top, 1))
    lo = hi - 1
    return hi if abs(levels[hi] - x) < abs(x - levels[lo]) else lo


@njit(cache=True)
def odometers(speeds, v_prev, odo, dt, ballistic):
    """Stage 2: each vehicle's distance over the step SUMO made (its own position update:
    the speed after it, or the mean of the speeds either side under ballistic update) [m];
    the odometers advance by it.  Returns (the distances, the odometers before)."""
    n = speeds.size
    moved = np.empty(n)
    odo0 = np.empty(n)
    for i in range(n):
        d = (0.5 * (speeds[i] + v_prev[i]) if ballistic else speeds[i]) * dt
        moved[i] = d
        odo0[i] = odo[i]
        odo[i] = odo[i] + d
    return moved, odo0


@njit(cache=True)
def past_edge_end(odo, end_odo, polling, corridors):
    """Stage 3, first look: the rows whose odometer is past their edge's end (their next
    edge is asked of SUMO), and of those that just got there the ones whose route runs a
    corridor (a corridor's exit may be due); those just there are marked polling."""
    n = odo.size
    poll = np.empty(n, np.int64)
    crossed = np.empty(n, np.int64)
    n_poll = n_crossed = 0
    for i in range(n):
        if odo[i] >= end_odo[i]:
            poll[n_poll] = i
            n_poll += 1
            if not polling[i]:
                polling[i] = True
                if corridors[i]:
                    crossed[n_crossed] = i
                    n_crossed += 1
    return poll[:n_poll], crossed[:n_crossed]


@njit(cache=True)
def moved_on(poll, r1, route_index):
    """Of rows ``poll``, whose route index SUMO gives as ``r1`` (-1: it knows none), those
    it moved on: (their positions k in ``poll``, their rows, their new route indices)."""
    at = np.empty(poll.size, np.int64)
    m = 0
    for k in range(poll.size):
        if r1[k] != route_index[poll[k]] and r1[k] >= 0:
            at[m] = k
            m += 1
    at = at[:m]
    return at, poll[at], r1[at]


@njit(cache=True)
def enter_edges(rows, r1, edge, pos, lane_len, odo, corridors, route_index, edge_col,
                entry_odo, end_odo, polling):
    """Stage 3, the vehicles of ``rows`` whose fronts moved onto route index ``r1`` (edge
    ``edge``), ``pos`` into a lane ``lane_len`` long: where they entered it (odometer) and
    where they leave it; polling ends.  Returns the positions whose route runs a corridor,
    and the route index each left and the odometer where it entered its new edge."""
    with_corridor = np.empty(rows.size, np.int64)
    r0_out = np.empty(rows.size, np.int64)
    entry_out = np.empty(rows.size)
    m = 0
    for k in range(rows.size):
        i = rows[k]
        entry = odo[i] - pos[k]
        r0_out[k] = route_index[i]
        entry_out[k] = entry
        route_index[i] = r1[k]
        edge_col[i] = edge[k]
        entry_odo[i] = entry
        end_odo[i] = entry + lane_len[k]
        polling[i] = False
        if corridors[i]:
            with_corridor[m] = k
            m += 1
    return with_corridor[:m], r0_out, entry_out


@njit(cache=True)
def compact_rows(z, floats, ints, bools, gone, n):
    """Drop rows ``gone`` (sorted, distinct) of the first ``n`` of the fleet's blocks in
    place, the runs of rows between them sliding down in their order: ``z`` holds a row per
    vehicle, the other blocks a column per vehicle."""
    at = gone[0]
    for g in range(gone.size):
        a = gone[g] + 1
        b = gone[g + 1] if g + 1 < gone.size else n
        if b > a:
            _slide_rows(z, a, b, at)
            _slide_columns(floats, a, b, at)
            _slide_columns(ints, a, b, at)
            _slide_columns(bools, a, b, at)
            at += b - a


@njit(cache=True, inline="always")
def _slide_rows(block, a, b, at):
    """Rows a..b-1 of ``block`` to at.. (at <= a: forward, so an overlap is safe)."""
    for i in range(b - a):
        for j in range(block.shape[1]):
            block[at + i, j] = block[a + i, j]


@njit(cache=True, inline="always")
def _slide_columns(block, a, b, at):
    """Columns a..b-1 of ``block`` to at.. (at <= a: forward, so an overlap is safe)."""
    for c in range(block.shape[0]):
        for i in range(b - a):
            block[c, at + i] = block[c, a + i]


@njit(cache=True, inline="always")
def sync_with_sumo(zk, v, v_sent, v_prev, dt, held_tol):
    """Stage 4a: where SUMO drove slower than commanded, the model takes SUMO's speed
    (stepper.correct_speed: no wind-up).  The model has no brake: SUMO's braking is the
    driver's, not a drivetrain state that should persist once released, so only a
    non-negative acceleration is kept.  A vehicle with no command yet (NaN) isn't held."""
    if abs(v - v_sent) > held_tol:
        zk[_SPEED] = v
        zk[_ACCEL] = _max((v - v_prev) / dt, 0.0)


@njit(cache=True, inline="always")
def driver_pedal(v_max, speed_factor, lane_speed, iri, ff, v, gain_N_per_m_s, max_N):
    """Stage 4b: the driver's pedal [N] toward the speed SUMO would choose
    (driver.driver_pedal, clipped to 0..max_N)."""
    v_des = _min(v_max, speed_factor * lane_speed)
    return _min(_max(ff * iri * v_des + gain_N_per_m_s * (v_des - v), 0.0), max_N)


@njit(cache=True, inline="always")
def exact_step(phi, gamma, row, zk, pedal, out):
    """Stage 5: one exact step, z ← Φ·z + Γ·u (stepper.step), into ``out``; each row's six
    products summed in einsum's order."""
    for r in range(6):
        a = phi[row, r, 0] * zk[0] + phi[row, r, 2] * zk[2] + phi[row, r, 4] * zk[4]
        b = phi[row, r, 1] * zk[1] + phi[row, r, 3] * zk[3] + phi[row, r, 5] * zk[5]
        out[r] = (a + b) + gamma[row, r] * pedal


@njit(cache=True, inline="always")
def speed_command(dx, v, dt, ballistic):
    """Stage 6: the speed [m/s] whose SUMO position update covers the model's distance
    ``dx`` [m] over the step (SUMO's ballistic update averages the old and new speed)."""
    return _max((2.0 * dx / dt - v) if ballistic else dx / dt, 0.0)


@njit(cache=True)
def paper_stage(rows, z, speeds, odo, v_sent, v_prev, v_max, speed_factor, edge, model,
                pedal_col, ft_col, net_speed, net_iri, iri_level, ff, ft_gain, phi, gamma,
                pedal_levels, unit_grid, n_iri, driver, gain_N_per_m_s, max_N, dt, ballistic,
                held_tol, cmd_tol):
    """Stages 4–6 of the paper's readings for fleet rows ``rows``: SUMO's speed where it
    held a vehicle, the pedal (the driver's, or the type's constant one, on the bank's
    levels), one exact model step, the speed command.

    Writes the fleet's ``z``, ``pedal_col`` and ``ft_col`` rows; returns the rows whose
    command changed (to be sent) and their commands [m/s].
    """
    n = rows.size
    send = np.empty(n, np.int64)
    cmds = np.empty(n)
    n_send = 0
    zk = np.empty(6)
    npd = pedal_levels.size
    for k in range(n):
        i = rows[k]
        v = speeds[i]
        for j in range(6):
            zk[j] = z[i, j]
        sync_with_sumo(zk, v, v_sent[i], v_prev[i], dt, held_tol)
        zk[_POS] = odo[i]
        e, m = edge[i], model[i]
        if driver:
            pidx = nearest_level(pedal_levels, unit_grid, driver_pedal(
                v_max[i], speed_factor[i], net_speed[e], net_iri[e], ff[m], zk[_SPEED],
                gain_N_per_m_s, max_N))
            pedal = pedal_levels[pidx]
        else:
            pedal = pedal_col[i]
            pidx = nearest_level(pedal_levels, unit_grid, pedal)
        exact_step(phi, gamma, (m * n_iri + iri_level[e]) * npd + pidx, zk, pedal, z[i])
        pedal_col[i] = pedal
        ft_col[i] = ft_gain[m] * z[i, _ENGINE]
        cmd = speed_command(z[i, _POS] - zk[_POS], v, dt, ballistic)
        if not abs(cmd - v_sent[i]) <= cmd_tol:  # a NaN (none sent yet) sends
            send[n_send] = i
            cmds[n_send] = cmd
            n_send += 1
    return send[:n_send], cmds[:n_send]


@njit(cache=True)
def book_energy(rows, speeds, moved, v_prev, edge, model, load_a, load_b, load_k, mass_kg,
                crr_per_iri, crr_v2, wheel_J_per_l, gain, cls, n_cls, step_s, max_N,
                distance_m, time_s, wheel_J, roughness_J, fuel_l, ft_col, pedal_col):
    """The physical mode's account of the step SUMO made: its road load
    (roadload.step_energy_J) booked per edge and class in the vehicles' order (as np.add.at
    books it), each vehicle's mean tractive force [N] and the pedal whose steady force
    that is into ``ft_col`` and ``pedal_col``.  ``load_*`` are (model, edge) tables, the
    rest per model; ``wheel_J_per_l`` is efficiency · LHV [MJ/l] · 1e6, which
    roadload.fuel_l divides by."""
    for k in range(rows.size):
        i = rows[k]
        e, m = edge[i], model[i]
        v0, v1, dx = v_prev[i], speeds[i], moved[i]
        safe = dx if dx > _TINY else 1.0
        inertia = mass_kg[m] * (v1 * v1 - v0 * v0) / (2.0 * safe) if dx > _TINY else 0.0
        vm = 0.5 * (v0 + v1)
        force = inertia + (load_a[m, e] + load_b[m, e] * vm * vm)
        work = _max(force, 0.0) * dx
        rough = load_k[m, e] * (crr_per_iri[m] + crr_v2[m] * vm * vm) * dx \
            if force > 0 else 0.0
        key = e * n_cls + cls[m]
        distance_m[key] += dx
        time_s[key] += step_s
        wheel_J[key] += work
        roughness_J[key] += rough
        fuel_l[key] += work / wheel_J_per_l[m]
        ft_col[i] = force
        pedal_col[i] = _min(_max(force / gain[m], 0.0), max_N)


@njit(cache=True)
def entering_speed_factors(rows, edge, sf_edge, speed_factor, sf_sent, v_max, model,
                           net_speed, rougher, field, vrough, top, tol):
    """The physical mode's speed factor for each vehicle of ``rows`` that entered an edge
    (send_speed_factors' rule; roadload.speed_factor_of, capped at the edge's top speed);
    marks its edge as chosen for.  Returns (rows to send, their factors)."""
    n = rows.size
    out_rows = np.empty(n, np.int64)
    out_sf = np.empty(n)
    n_out = 0
    for k in range(n):
        i = rows[k]
        e = edge[i]
        if sf_edge[i] == e:
            continue
        m = model[i]
        lane = net_speed[e]
        sf0 = speed_factor[i]
        v_base = _min(v_max[i], lane * sf0)
        if rougher[m, e]:
            factor = _min(field[m, e], vrough[m, e] / _max(v_base, _TINY))
        else:
            factor = 1.0
        v_des = _min(v_base * factor, top[m, e])
        sf = v_des / lane if v_des < v_base else sf0
        sf_edge[i] = e
        now = sf0 if sf_sent[i] != sf_sent[i] else sf_sent[i]
        if abs(sf - now) > tol:
            out_rows[n_out] = i
            out_sf[n_out] = sf
            n_out += 1
    return out_rows[:n_out], out_sf[:n_out]


@njit(cache=True)
def physical_stage(rows, speeds, moved, v_prev, edge, model, load_a, load_b, load_k, mass_kg,
                   crr_per_iri, crr_v2, wheel_J_per_l, gain, cls, n_cls, step_s, max_N,
                   distance_m, time_s, wheel_J, roughness_J, fuel_l, ft_col, pedal_col,
                   sf_edge, speed_factor, sf_sent, v_max, net_speed, rougher, field, vrough,
                   top, tol):
    """The physical mode's stage for fleet rows ``rows``: :func:`book_energy`, then
    :func:`entering_speed_factors` (the two write different columns), in one call: right
    after SUMO's step a call costs more than either loop.  Returns (rows to send, their
    speed factors)."""
    book_energy(rows, speeds, moved, v_prev, edge, model, load_a, load_b, load_k, mass_kg,
                crr_per_iri, crr_v2, wheel_J_per_l, gain, cls, n_cls, step_s, max_N,
                distance_m, time_s, wheel_J, roughness_J, fuel_l, ft_col, pedal_col)
    return entering_speed_factors(rows, edge, sf_edge, speed_factor, sf_sent, v_max, model,
                                  net_speed, rougher, field, vrough, top, tol)


def warm() -> None:
    """Compile (or load from the cache) every kernel for the types a run passes it, on a
    one-vehicle fleet: a fork server calls this before its first fork, so that no run pays
    for it.  The network's per-edge arrays are read-only (``net_arrays``), a type of their
    own to numba; ``tests/test_step_kernels.py`` checks that a run adds no signature."""
    i1, f1 = np.zeros(1, np.int64), np.zeros(1)
    z = np.zeros((1, 6))
    net = np.ones(1)
    net.flags.writeable = False  # as NetArrays holds its per-edge arrays
    paper_stage(i1, z, f1, f1.copy(), np.full(1, np.nan), f1.copy(), np.ones(1), np.ones(1),
                i1, i1, f1.copy(), f1.copy(), net, net, i1, f1.copy(), f1.copy(),
                np.zeros((1, 6, 6)), np.zeros((1, 6)), np.zeros(1), False, 1, True, 1.0, 1.0,
                1.0, False, 1e-6, 1e-4)
    t = np.zeros((1, 1))
    book_energy(i1, f1, f1.copy(), f1.copy(), i1, i1, t, t.copy(), t.copy(), np.ones(1), f1,
                f1.copy(), np.ones(1), np.ones(1), i1, 1, 1.0, 1.0, f1.copy(), f1.copy(),
                f1.copy(), f1.copy(), f1.copy(), f1.copy(), f1.copy())
    entering_speed_factors(i1, i1, np.full(1, -1), np.ones(1), np.full(1, np.nan), np.ones(1),
                           i1, net, np.zeros((1, 1), np.bool_), t.copy() + 1, t + 1, t + 1,
                           1e-9)
    physical_stage(i1, f1, f1.copy(), f1.copy(), i1, i1, t, t.copy(), t.copy(), np.ones(1),
                   f1, f1.copy(), np.ones(1), np.ones(1), i1, 1, 1.0, 1.0, f1.copy(),
                   f1.copy(), f1.copy(), f1.copy(), f1.copy(), f1.copy(), f1.copy(),
                   np.full(1, -1), np.ones(1), np.full(1, np.nan), np.ones(1), net,
                   np.zeros((1, 1), np.bool_), t.copy() + 1, t + 1, t + 1, 1e-9)
    b1 = np.zeros(1, np.bool_)
    odometers(f1, f1.copy(), f1.copy(), 1.0, False)
    compact_rows(z, np.zeros((1, 1)), np.zeros((1, 1), np.int64), np.zeros((1, 1), np.bool_),
                 i1.copy(), 1)
    past_edge_end(f1, f1.copy(), b1, b1.copy())
    moved_on(i1, i1.copy(), i1.copy())
    enter_edges(i1, i1.copy(), i1.copy(), f1.copy(), f1.copy(), f1.copy(), b1, i1.copy(),
                i1.copy(), f1.copy(), f1.copy(), b1.copy())
