"""The 200-section programme study on the synthetic grid, reduced, through ``cli.main`` with
real SUMO (no mocks): 2 IRI levels × 1 seed, 200 s, a 2-year period, one treatment. It
checks the scale (200 sections), the solve, the budgets and the condition target."""

import csv
import json
import time
from pathlib import Path

import pytest

from sumo_mobility import cli

pytestmark = [pytest.mark.sumo, pytest.mark.slow]

ROOT = Path(__file__).resolve().parent.parent
STUDY = ROOT / "scenarios" / "programme_synthetic_grid.toml"

REDUCED = ["levels=[1.0, 7.0]", "seeds=[1]", "set.sumo.end_s=200", "period_yr=2",
           "check_years=[0, 1]", "periods_per_year=40000", "budget_per_yr=250000.0",
           "max_poor_share=0.68",
           'treatments=[{name = "preventive", unit_cost_per_m2 = 8.0, '
           'iri_after_m_per_km = 2.2, service_life_yr = 4}]']


def _rows(path: Path) -> list:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def done(tmp_path_factory):
    out = tmp_path_factory.mktemp("synthetic") / "out"
    args = ["programme", str(STUDY), "--out", str(out), "--no-progress"]
    for s in REDUCED:
        args += ["--set", s]
    t0 = time.perf_counter()
    assert cli.main(args) == 0
    return out, time.perf_counter() - t0


def test_two_hundred_sections_solved_within_budgets_and_target(done):
    out, wall_s = done
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["sections"]) == 200
    assert len(_rows(out / "sections.csv")) == 200
    assert summary["status"] == "optimal"
    assert summary["npv"] > 0
    works = _rows(out / "programme.csv")
    assert works, "the reduced study should fund some works"
    budget = _rows(out / "budget.csv")
    assert [int(r["year"]) for r in budget] == [0, 1]
    for r in budget:
        year = int(r["year"])
        cost = sum(float(w["cost"]) for w in works if int(w["year"]) == year)
        assert cost == pytest.approx(float(r["spent"]))
        assert float(r["spent"]) <= float(r["available"]) * (1 + 1e-9)
    cond = _rows(out / "condition.csv")
    assert [int(r["year"]) for r in cond] == [0, 1]
    for r in cond:
        assert float(r["max_poor_share"]) == pytest.approx(0.68)
        assert float(r["poor_share"]) <= 0.68 + 1e-9
    # the target binds: without the programme the network is poorer than the target
    assert max(float(r["poor_share_do_nothing"]) for r in cond) > 0.68
    print(f"reduced 200-section study: {wall_s:.1f} s wall")
