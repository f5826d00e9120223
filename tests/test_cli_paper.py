import json

import pytest

from sumo_mobility.cli import main

ROW_KEYS = {"iri_m_per_km", "pedal_force_N", "tractive_force_N", "paper_s", "model_s",
            "mobility_only_s"}
PARAM_KEYS = {"mass_kg", "frontal_area_m2", "drag_coefficient", "air_density_kg_m3",
              "wheel_radius_m", "wheels_alpha", "driving_wheels_beta"}


@pytest.fixture(scope="module")
def paper_json(capsys_module=None):
    import contextlib
    import io
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["paper", "--json"]) == 0
    return json.loads(buf.getvalue())


def test_json_has_every_named_field(paper_json):
    assert paper_json["readings"]
    names = {r["name"] for r in paper_json["readings"]}
    assert {"paper", "settling47", "distance"} <= names
    for r in paper_json["readings"]:
        assert {"name", "params", "rms_log_error_diagonal", "rms_log_error_full", "rows"} <= set(r)
        assert PARAM_KEYS <= set(r["params"])
        assert len(r["rows"]) == 48
        for row in r["rows"]:
            assert ROW_KEYS <= set(row)


def test_json_says_which_cells_no_capped_reading_can_reproduce(paper_json):
    rows = paper_json["readings"][0]["rows"]
    flagged = [row for row in rows if row["note"] and "47 m/s" in row["note"]]
    assert flagged and all(row["paper_s"] <= 1000 / 47 for row in flagged)


def test_text_report_and_plots(tmp_path, capsys):
    assert main(["paper", "--plots", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "RMS log error" in out and "settling47" in out and "faster than" in out
    for f in ("step_responses.png", "model_vs_paper.png"):
        assert (tmp_path / f).stat().st_size > 10_000


def test_bad_paper_dir_is_a_clear_error_not_a_traceback(tmp_path, capsys):
    assert main(["paper", "--paper-dir", str(tmp_path)]) == 2
    assert "table1.csv" in capsys.readouterr().err
