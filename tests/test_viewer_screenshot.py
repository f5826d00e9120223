"""The recording as a viewer shows it: what the default layout's views show at the time the
picture is taken (read back from the .rrd with ``rerun.chunk.RrdReader``, the recording and
its blueprint store), that it names no path of this machine, and the picture itself, taken in
Rerun's web viewer in headless Chromium (``scripts/rrd_screenshot.py``)."""

import importlib.util
import os
import subprocess
import sys
import uuid
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO
from PIL import Image

from sumo_mobility import scenario, simulation
from sumo_mobility.scenario import with_changes

SCRIPTS = REPO / "scripts"


def _screenshot_script():
    spec = importlib.util.spec_from_file_location("rrd_screenshot", SCRIPTS / "rrd_screenshot.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def browser():
    """Skip (with what is missing) on a machine without the screenshot's tools, but fail
    under ``CI=true``: ``.ci/run`` installs chromium, node and playwright-core."""
    missing = _screenshot_script().missing_tools()
    if missing:
        if os.environ.get("CI") == "true":
            pytest.fail("CI must provide " + "; ".join(missing) + " (.ci/run installs them)")
        pytest.skip("needs " + "; ".join(missing) + "; .ci/run installs them")


@pytest.fixture(scope="module")
def corridor_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("viewer")
    s = with_changes(scenario.load(REPO / "scenarios" / "urban_corridor.toml"), end_s=600.0)
    r = simulation.run(s, d / "run")
    return r, Path(r.files["rerun"])


# -- the .rrd, read back ---------------------------------------------------------------------
def recording(path) -> dict[str, dict]:
    """entity path -> {"static": bool, "times": [sim_time s], "strings": [every string]}."""
    from rerun.chunk import RrdReader
    out = defaultdict(lambda: {"static": False, "times": [], "strings": []})
    for chunk in RrdReader(path).stream():
        e = out[chunk.entity_path]
        batch = chunk.to_record_batch().to_pydict()
        if chunk.is_static:
            e["static"] = True
        e["times"] += [t.total_seconds() for t in batch.get("sim_time", ())]
        for name, column in batch.items():
            e["strings"] += [x for x in _flat(column) if isinstance(x, str)]
    return dict(out)


def _flat(v):
    if isinstance(v, (list, tuple)):
        for x in v:
            yield from _flat(x)
    elif isinstance(v, dict):
        for x in v.values():
            yield from _flat(x)
    else:
        yield v


def default_views(path) -> list[dict]:
    """The views of the .rrd's default blueprint, reached from its viewport's root container:
    each {"name", "class", "origin", "query" (expressions), "view_range" (TimeAxis or None)}."""
    from rerun.chunk import RrdReader
    reader = RrdReader(path)
    (store,) = reader.blueprints()
    comp: dict[str, dict] = defaultdict(dict)
    for chunk in reader.stream(store=store):
        for k, v in chunk.to_record_batch().to_pydict().items():
            if ":" in k:
                comp[chunk.entity_path][k] = v[-1]  # the latest row
    root = comp["/viewport"]["ViewportBlueprint:root_container"][0]
    views, todo = [], [f"container/{uuid.UUID(bytes=bytes(root))}"]
    while todo:
        item = todo.pop(0)
        c = comp["/" + item]
        if item.startswith("container/"):
            todo += c["ContainerBlueprint:contents"]
            continue
        origin = c["ViewBlueprint:space_origin"][0]
        axis = comp.get(f"/{item}/TimeAxis", {}).get("TimeAxis:view_range")
        views.append({"name": (c.get("ViewBlueprint:display_name") or [item])[0],
                      "class": c["ViewBlueprint:class_identifier"][0], "origin": origin,
                      "query": [q.replace("$origin", origin.rstrip("/") or "")
                                for q in comp[f"/{item}/ViewContents"]["ViewContents:query"]],
                      "view_range": axis[0] if axis else None})
    return views


def shown(query: list[str], entity: str) -> bool:
    """Whether an entity query (``+``/``-`` expressions, ``/**`` subtrees) includes ``entity``:
    the most specific matching rule wins, the last of equally specific ones."""
    best = None
    for order, q in enumerate(query):
        q = q.strip()
        include = not q.startswith("-")
        rule = q.lstrip("+-").strip()
        subtree = rule.endswith("/**")
        rule = "/" + rule.removesuffix("/**").strip("/")
        rule = rule.rstrip("/") or "/"
        if subtree:
            hit = rule == "/" or entity == rule or entity.startswith(rule + "/")
        else:
            hit = entity == rule
        if hit:
            key = (len([p for p in rule.split("/") if p]), not subtree, order)
            if best is None or key > best[0]:
                best = (key, include)
    return best is not None and best[1]


#: What the viewer shows of a time series without a stated x range: about a minute around
#: the time cursor (the README's old picture spanned 19:30 to 20:20 at a cursor at 20:00), so
#: the half a minute before the cursor is what a view without one surely shows [s].
DEFAULT_WINDOW_S = 30.0


def window(view: dict, shot_s: float) -> tuple[float, float]:
    """The sim_time interval [s] a view shows data from when the cursor is at ``shot_s``."""
    if view["class"] != "TimeSeries":
        return -np.inf, shot_s  # latest-at: anything logged up to the cursor
    r = view["view_range"]
    if r is None:
        return shot_s - DEFAULT_WINDOW_S, shot_s
    assert r == {"start": None, "end": None}, f"{view['name']}: view range {r} not understood"
    return -np.inf, shot_s  # the whole run


@pytest.mark.sumo
def test_every_view_of_the_default_blueprint_has_data_when_the_shot_is_taken(corridor_run):
    _, rrd = corridor_run
    rec = recording(rrd)
    views = default_views(rrd)
    assert {v["class"] for v in views} == {"2D", "TimeSeries", "TextDocument"}
    # the network, the corridors, 4 tabs of sampled series (one a quantity), 3 documents
    assert len(views) == 9, [v["name"] for v in views]
    # a viewer opening the file follows it to its end: the picture is of the last logged time
    shot_s = max(t for e in rec.values() for t in e["times"])
    assert shot_s == pytest.approx(600.0, abs=2.0)
    for v in views:
        entities = [e for e in rec if shown(v["query"], e)]
        assert entities, f"view {v['name']!r} ({v['query']}) shows no entity"
        lo, hi = window(v, shot_s)
        for e in entities:
            d = rec[e]
            if d["times"]:  # data over time: some of it where the view looks
                assert any(lo <= t <= hi for t in d["times"]), \
                    f"view {v['name']!r}: {e} has no row in [{lo:g}, {hi:g}] s"
            else:
                assert d["static"], f"view {v['name']!r}: {e} has no row at all"
    by_name = {v["name"]: v for v in views}
    # the views the README names: vehicles on the network, and the sampled vehicles' series
    assert shown(by_name["network by IRI, vehicles by speed"]["query"], "/vehicles")
    sampled = [v for v in views if v["origin"] == "/series"]
    assert len(sampled) == 4
    for v in sampled:  # one quantity in one unit, of each of the 50 sampled vehicles
        got = [e for e in rec if shown(v["query"], e)]
        assert len(got) == 50 and len({e.rsplit("/", 1)[1] for e in got}) == 1, v["name"]
    assert by_name["sampled vehicles: speed [m/s]"]


@pytest.mark.sumo
def test_the_recording_names_no_path_of_this_machine(corridor_run, tmp_path):
    r, rrd = corridor_run
    rec = recording(rrd)
    here = [str(REPO), str(REPO).lstrip("/"), str(rrd.parent), str(Path.home())]
    for entity, d in rec.items():
        for s in d["strings"]:
            for p in here:
                assert p not in s, f"{entity} names {p!r}: ...{s[max(s.find(p) - 80, 0):][:200]}"
    settings = "\n".join(rec["/settings"]["strings"])
    # the scenario's files as the scenario file names them (relative to its folder)
    assert '"net": "../networks/urban_corridor/urban_corridor.net.xml"' in settings
    assert '"source": "urban_corridor.toml"' in settings
    summary = "\n".join(rec["/corridors/summary"]["strings"])
    assert '"../networks/urban_corridor/urban_corridor.net.xml"' in summary


def test_paths_in_a_recording_are_relative_or_under_home(tmp_path):
    from sumo_mobility.simulation.rerun_log import portable, portable_path
    base = tmp_path / "scenarios"
    assert portable_path(tmp_path / "networks" / "a.net.xml", base) == "../networks/a.net.xml"
    assert portable_path(base / "b.rou.xml", base) == "b.rou.xml"
    assert portable_path(Path.home() / "nets" / "c.net.xml", None) == "~/nets/c.net.xml"
    assert portable_path("/elsewhere/d.net.xml", None) == "d.net.xml"
    run = tmp_path / "out" / "run"
    (tmp_path / "networks").mkdir()
    (tmp_path / "networks" / "a.net.xml").write_text("")
    # SUMO's command line names files relative to the run folder, lists joined by commas
    got = portable({"cmd": ["sumo", "--net-file", "../../networks/a.net.xml", "--log",
                            "sumo_log.txt", "-a", "../../networks/a.net.xml,in/b.add.xml"],
                    "opts": (("additional-files", f"{base}/x.xml,{base}/y.xml"),)}, base, run)
    assert got == {"cmd": ["sumo", "--net-file", "../networks/a.net.xml", "--log",
                           "sumo_log.txt", "-a", "../networks/a.net.xml,in/b.add.xml"],
                   "opts": [["additional-files", "x.xml,y.xml"]]}


# -- the picture -------------------------------------------------------------------------------
#: Where the default layout puts each view in a 1440 x 900 window (x0, y0, x1, y1) [px]:
#: the 2D view left (3 shares of 5), the two time series and the documents on the right.
REGIONS = {"network by IRI, vehicles by speed": (20, 60, 840, 660),
           "corridor travel times [s]": (885, 70, 1430, 235),
           "sampled vehicles: speed [m/s]": (885, 300, 1430, 450),
           "documents (settings)": (885, 500, 1430, 660)}


def coloured(px: np.ndarray) -> np.ndarray:
    """Pixels with a colour (data lines, IRI colours, syntax colours), not a grey of the
    viewer's background, grid lines or plain text."""
    px = px.astype(int)
    return (px.max(axis=1) - px.min(axis=1)) > 60


@pytest.mark.sumo
@pytest.mark.browser
@pytest.mark.slow
def test_screenshot_of_a_shipped_scenario_shows_the_recording(browser, corridor_run, tmp_path):
    _, rrd = corridor_run
    shot = tmp_path / "shot.png"
    subprocess.run([sys.executable, str(SCRIPTS / "rrd_screenshot.py"), str(rrd), "-o", str(shot)],
                   check=True, timeout=300)
    # and the viewer's server is gone again (it must not outlive the script)
    left = subprocess.run(["pgrep", "-f", f"serve-web.*{rrd}"], capture_output=True)
    assert left.returncode == 1, left.stdout
    img = np.asarray(Image.open(shot).convert("RGB"))
    assert img.shape[0] >= 900 and img.shape[1] >= 1440, img.shape
    # not blank, not a loading screen (one flat colour with a line of text)
    assert len(np.unique(img.reshape(-1, 3) // 8, axis=0)) > 300
    for name, (x0, y0, x1, y1) in REGIONS.items():
        px = img[y0:y1, x0:x1].reshape(-1, 3)
        colours = len(np.unique(px // 8, axis=0))
        background = np.all(px == np.median(px, axis=0).astype(px.dtype), axis=1)
        assert colours > 40, (name, colours)
        assert (~background).mean() > 0.01, (name, (~background).mean())
        # each view draws data in colour: lines, the network, the document's strings
        assert coloured(px).sum() > 300, (name, coloured(px).sum())
    # the 2D view: the IRI scale's reds and greens are there
    view = img[60:660, 20:840].reshape(-1, 3).astype(int)
    r_, g_, b_ = view[:, 0], view[:, 1], view[:, 2]
    assert ((r_ > 180) & (g_ < 90) & (b_ < 90)).sum() > 50  # poor road (red)
    assert ((g_ > 130) & (r_ < 170) & (b_ < 110)).sum() > 50  # good road (green)
