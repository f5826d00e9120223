import json
from importlib import resources

import numpy as np
import pytest

from sumo_mobility.model import presets
from sumo_mobility.paper import calibration as calibration_module
from sumo_mobility.paper.calibration import BOUNDS


def test_shipped_presets_are_what_the_fit_gives_today(calibration):
    shipped = json.loads(resources.files("sumo_mobility.model").joinpath("presets.json").read_text())
    fitted = {r.name: r for r in calibration.readings if r.rms_log_error_diagonal is not None}
    assert set(shipped["presets"]) == set(fitted)
    for name, entry in shipped["presets"].items():
        for key, value in entry["params"].items():
            got = fitted[name].params.flat()[key]
            if isinstance(value, str):
                assert got == value
            else:  # least squares stops within its tolerances; 1e-4 relative is far below them
                assert got == pytest.approx(value, rel=1e-4), (name, key)


def test_best_reading_meets_the_diagonal_target(calibration):
    best = calibration.best()
    assert best.rms_log_error_diagonal <= 0.08, best.name


def test_literal_reading_cannot_span_the_table(calibration):
    paper = next(r for r in calibration.readings if r.name == "paper")
    assert paper.rms_log_error_diagonal > 0.2  # the point: it is kept, not tuned


def test_fitted_parameters_stay_within_their_bounds(calibration):
    for r in calibration.readings:
        flat = r.params.flat()
        for name in r.free:
            lo, hi = BOUNDS[name]
            assert lo * (1 - 1e-9) <= flat[name] <= hi * (1 + 1e-9)


def test_settling47_reaches_47_m_s():
    from sumo_mobility.model.mobility import steady_speed_paper_m_s
    assert steady_speed_paper_m_s(presets.get("settling47")) == pytest.approx(47.0, rel=1e-12)


def test_cells_faster_than_47_m_s_allow_are_flagged(calibration):
    rows = calibration.readings[0].rows
    fast = rows["paper_s"] <= 1000.0 / 47.0
    assert fast.any()
    assert np.array_equal(~rows["feasible_at_47"].to_numpy(), fast.to_numpy())


def test_fit_on_full_table_is_the_better_fit_there(paper_tables, calibration):
    """A fit to all 48 cells does at least as well on them as the fit to the 12 diagonal
    cells does, and no better on the diagonal; each error is the RMS of its cells' logs."""
    k = calibration.static_gain
    full = calibration_module.fit_reading("distance", k, paper_tables.table2, fit_on="full")
    diag = next(r for r in calibration.readings if r.name == "distance")
    assert len(full.rows) == len(paper_tables.table2) == 48
    err = np.log(full.rows["model_s"] / full.rows["paper_s"])
    assert np.isfinite(full.rms_log_error_full) and full.rms_log_error_full > 0
    assert full.rms_log_error_full == pytest.approx(float(np.sqrt(np.mean(err ** 2))), rel=1e-12)
    on_diag = err[full.rows["is_diagonal"]]
    assert full.rms_log_error_diagonal == pytest.approx(float(np.sqrt(np.mean(on_diag ** 2))),
                                                        rel=1e-12)
    assert full.rms_log_error_full <= diag.rms_log_error_full
    assert diag.rms_log_error_diagonal <= full.rms_log_error_diagonal


def test_missing_tables_are_a_clear_error(tmp_path):
    from sumo_mobility.paper import tables as paper_tables
    with pytest.raises(FileNotFoundError, match="table1.csv"):
        paper_tables.load(tmp_path)


def test_malformed_table_names_the_file_and_column(tmp_path, paper_tables):
    from sumo_mobility.paper import tables as pt
    for f in pt.FILES:
        (tmp_path / f).write_text((paper_tables.source / f).read_text())
    t2 = (tmp_path / "table2.csv").read_text().replace("time_s", "seconds")
    (tmp_path / "table2.csv").write_text(t2)
    with pytest.raises(ValueError, match=r"table2\.csv.*time_s"):
        pt.load(tmp_path)
