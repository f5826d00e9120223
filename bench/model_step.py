"""Cost of one batched model step per vehicle, next to SUMO's own step per vehicle.

Both modes: the paper's readings (the exact bank of Φ, Γ) and the physical mode (the
chain's exact hold and the road load's closed-form step, all four classes mixed).

Run: python bench/model_step.py
Both are measured in this one run, so the ratio is meaningful on a noisy machine.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from sumo_mobility import vehicle_classes  # noqa: E402
from sumo_mobility.model import physical, presets
from sumo_mobility.model.params import VEHICLE_CLASSES  # noqa: E402
from sumo_mobility.model.stepper import DiscreteBank, initial_state, step  # noqa: E402

SIZES = (100, 1_000, 10_000, 100_000)
TARGET_US = 0.3


def model_cost_us(n: int, rng) -> float:
    models = [presets.get(name) for name in presets.names()]
    iri_levels = np.round(np.linspace(1.0, 8.0, 30), 2)
    pedal_levels = np.arange(0.0, 201.0, 1.0)
    bank = DiscreteBank.build(models, iri_levels, pedal_levels, 1.0)
    rows = bank.index(rng.integers(0, len(models), n), rng.integers(0, iri_levels.size, n),
                      rng.integers(0, pedal_levels.size, n))
    pedal = bank.pedal_levels[rng.integers(0, pedal_levels.size, n)]
    z = initial_state(n)
    reps = max(20, 2_000_000 // n)
    best = np.inf
    for _ in range(5):  # best of 5: the least disturbed measurement
        t0 = time.perf_counter()
        for _ in range(reps):
            z = step(bank, z, rows, pedal)
        best = min(best, (time.perf_counter() - t0) / reps)
    return best / n * 1e6


def physical_cost_us(n: int, rng) -> float:
    models = [vehicle_classes.physical_defaults(c) for c in VEHICLE_CLASSES]
    bank = physical.ChainBank.build(models, 1.0)
    which = rng.integers(0, len(models), n)
    pedal = rng.uniform(0.0, 200.0, n)
    iri, grade = rng.uniform(1.0, 8.0, n), rng.uniform(-0.04, 0.04, n)
    st = physical.PhysicalState.at_rest(n)
    st.speed_m_s[:] = rng.uniform(0.0, 30.0, n)
    reps = max(20, 1_000_000 // n)
    best = np.inf
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(reps):
            physical.step(bank, which, st, pedal, iri, grade, 1.0)
        best = min(best, (time.perf_counter() - t0) / reps)
    return best / n * 1e6


def sumo_cost_us() -> tuple[float, float]:
    import libsumo
    from gridgen import make_grid
    with tempfile.TemporaryDirectory() as d:
        cfg = make_grid(Path(d), junctions=6, vehicles_per_hour=9000)
        libsumo.start(["sumo", "-c", str(cfg)])
        try:
            for _ in range(400):  # fill the network
                libsumo.simulationStep()
            steps, veh, t0 = 300, 0, time.perf_counter()
            for _ in range(steps):
                libsumo.simulationStep()
                veh += libsumo.vehicle.getIDCount()
            elapsed = time.perf_counter() - t0
        finally:
            libsumo.close()
    return elapsed / veh * 1e6, veh / steps


def main() -> int:
    rng = np.random.default_rng(0)
    sumo_us, running = sumo_cost_us()
    print(f"SUMO's own simulation step (libsumo, generated 6x6 signalised grid, "
          f"{running:.0f} vehicles running): {sumo_us:.3f} us per vehicle")
    costs = {}
    for n in SIZES:
        costs[n] = model_cost_us(n, rng)
        print(f"model step, {n:>7} vehicles: {costs[n]:.3f} us per vehicle "
              f"({costs[n] / sumo_us:.3f} x SUMO's per-vehicle step)")
    phys = {}
    for n in SIZES:
        phys[n] = physical_cost_us(n, rng)
        print(f"physical step, {n:>7} vehicles: {phys[n]:.3f} us per vehicle "
              f"({phys[n] / sumo_us:.3f} x SUMO's per-vehicle step)")
    c = costs[10_000]
    print(f"TARGET model_step_10k_us_per_vehicle: measured {c:.3f}, target <= {TARGET_US}, "
          f"{'met' if c <= TARGET_US else 'missed'}")
    cp = phys[10_000]
    print(f"TARGET physical_step_10k_us_per_vehicle: measured {cp:.3f}, target <= {TARGET_US}, "
          f"{'met' if cp <= TARGET_US else 'missed'}")
    r = c / sumo_us
    print(f"TARGET model_step_vs_sumo_step_ratio_10k: measured {r:.3f}, target < 1, "
          f"{'met' if r < 1 else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
