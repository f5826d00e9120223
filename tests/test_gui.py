"""sumo-gui under Xvfb: a real window, the same controller through TraCI, a real screenshot."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import REPO, require_tool, skip_or_fail, wait_until
from matplotlib.colors import rgb_to_hsv
from matplotlib.image import imread

from sumo_mobility import cli, network, scenario, simulation
from sumo_mobility.simulation import gui

SC = REPO / "scenarios"
NET = REPO / "networks" / "urban_corridor" / "urban_corridor.net.xml"


def _sumo_gui_starts() -> None:
    """sumo-gui can start here: it links OpenGL libraries (libgl1, libglu1-mesa) that a
    machine without a desktop may not have; a skip saying so, a failure under CI."""
    exe = network.sumo_binary("sumo-gui")
    probe = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=300)
    if probe.returncode != 0:
        skip_or_fail(f"sumo-gui does not start ({probe.stderr.strip()[-300:]}): install "
                     "libgl1 libglu1-mesa libgl1-mesa-dri (.ci/run does)")


@pytest.fixture(scope="module")
def display():
    """An X display of our own: Xvfb, ready when its socket exists."""
    xvfb = require_tool("Xvfb", "sumo-gui needs a display: apt-get install xvfb")
    _sumo_gui_starts()
    number = next(n for n in range(90, 200) if not Path(f"/tmp/.X11-unix/X{n}").exists()
                  and not Path(f"/tmp/.X{n}-lock").exists())
    proc = subprocess.Popen([xvfb, f":{number}", "-screen", "0", "1400x900x24", "-nolisten",
                             "tcp"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)
    try:
        wait_until(lambda: Path(f"/tmp/.X11-unix/X{number}").exists(), 120,
                   f"Xvfb :{number} listening", proc)
    except BaseException:
        proc.kill()
        proc.wait()
        raise
    old = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = f":{number}"
    yield f":{number}"
    if old is None:
        os.environ.pop("DISPLAY", None)
    else:
        os.environ["DISPLAY"] = old
    proc.terminate()
    proc.wait(timeout=120)


#: hue bands of the IRI scale (green good, yellow fair, red poor), in matplotlib's 0..1 hues
HUES = {"green": (0.22, 0.45), "yellow": (0.11, 0.20), "red": (-0.03, 0.04)}


def _shares(png: Path) -> dict:
    """Share of the picture's pixels in each hue band of the IRI colours (saturated ones)."""
    img = imread(png)[..., :3].astype(float)
    hsv = rgb_to_hsv(img / 255.0 if img.max() > 1.0 else img)
    hue = np.where(hsv[..., 0] > 0.97, hsv[..., 0] - 1.0, hsv[..., 0])
    vivid = (hsv[..., 1] > 0.5) & (hsv[..., 2] > 0.3)
    return {name: float((vivid & (hue >= lo) & (hue < hi)).mean())
            for name, (lo, hi) in HUES.items()}


@pytest.mark.gui
@pytest.mark.sumo
def test_a_run_in_sumo_gui_is_the_libsumo_run_and_shows_the_iri(display, tmp_path):
    s = scenario.with_changes(scenario.load(SC / "urban_corridor.toml", [("rerun.mode", "off")]),
                              end_s=420.0)
    shot = tmp_path / "view.png"
    session = simulation.Session(s, tmp_path / "gui", gui=simulation.GuiOptions(delay_ms=0))

    def picture(t, fleet, commands):
        if t == 300.0:
            session.lib.gui.screenshot("View #0", str(shot))

    session.add_observer(picture)
    session.run_to_end()
    through_gui = session.result()
    direct = simulation.run(s, tmp_path / "libsumo")
    assert len(direct.travel_times) > 10
    pd.testing.assert_frame_equal(through_gui.travel_times, direct.travel_times)
    assert through_gui.stats["sumo_command"][0].endswith("sumo-gui")
    shares = _shares(shot)
    # the corridor's segments run from good (1.5) to poor (5.9): every colour band is there
    assert all(v > 0.0005 for v in shares.values()), shares
    settings = (tmp_path / "gui" / gui.SETTINGS_FILE).read_text()
    assert 'edgeParam="iri"' in settings and "by speed" in settings


@pytest.mark.gui
@pytest.mark.sumo
def test_iri_show_gui_colours_a_network_by_iri(display, tmp_path):
    shot = tmp_path / "net.png"
    assert cli.main(["iri", "show", str(NET), "--gui", "--screenshot", str(shot)]) == 0
    shares = _shares(shot)
    assert all(v > 0.0005 for v in shares.values()), shares


def test_the_configs_own_gui_settings_are_kept_with_our_colours(tmp_path):
    theirs = tmp_path / "theirs.xml"
    theirs.write_text('<viewsettings><scheme name="real world"/><delay value="100"/>'
                      '<viewport zoom="300" x="10" y="20"/></viewsettings>')
    out = gui.write_settings(tmp_path / "ours.xml", theirs)
    text = out.read_text()
    assert 'zoom="300"' in text and 'value="100"' in text and "real world" not in text
    out = gui.write_settings(tmp_path / "ours2.xml", theirs, delay_ms=20)
    assert 'value="20.0"' in out.read_text() and 'value="100"' not in out.read_text()
