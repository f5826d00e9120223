"""sumo-gui's view of a run: edges coloured by IRI, vehicles by speed.

The view settings are a sumo-gui ``<viewsettings>`` file.  sumo-gui selects a colour
scheme by its index in the list it builds; in SUMO 1.28 index 31 of the lane schemes is
"by param (numerical, streetwise)" (``GUILane::getColorValue`` reads the edge param named
by ``edgeParam`` there) and index 8 of the vehicle schemes "by speed".  A config's own
gui-settings-file is kept (its viewport, delay, decals, breakpoints); only its colour
scheme is replaced by ours.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

SETTINGS_FILE = "gui_settings.xml"
SCHEME = "sumo_mobility IRI"
EDGE_BY_PARAM = 31  # "by param (numerical, streetwise)" in SUMO 1.28's lane schemes
VEHICLE_BY_SPEED = 8  # "by speed" in SUMO 1.28's vehicle schemes
#: IRI [m/km] → colour: good green, the paper's 3.0 yellow, poor red (as the Rerun view)
IRI_COLOURS = ((1.0, "0,160,0"), (3.0, "230,210,0"), (6.0, "210,0,0"))
#: speed [m/s] → colour
SPEED_COLOURS = ((0.0, "40,40,255"), (5.0, "0,200,255"), (10.0, "255,255,255"),
                 (15.0, "255,160,0"), (25.0, "255,0,255"))
NO_IRI_COLOUR = "170,170,170"  # edges without an iri param (footpaths, rail)
WINDOW_SIZE = (1200, 700)  # sumo-gui's window [px], where the config sets none
SETTLE_STEPS = 3  # steps before a screenshot of a network alone, for the first drawing


def scheme() -> ET.Element:
    """Our ``<scheme>``: edges coloured by their ``iri`` param, vehicles by speed."""
    sc = ET.Element("scheme", name=SCHEME)
    edges = ET.SubElement(sc, "edges", laneEdgeMode=str(EDGE_BY_PARAM), edgeParam="iri",
                          widthExaggeration="3.0")
    cs = ET.SubElement(edges, "colorScheme", name="by param (numerical, streetwise)",
                       interpolated="1")
    for threshold, colour in IRI_COLOURS:
        ET.SubElement(cs, "entry", color=colour, threshold=repr(threshold))
    ET.SubElement(cs, "entry", color=NO_IRI_COLOUR, name="missing data")
    vehicles = ET.SubElement(sc, "vehicles", vehicleMode=str(VEHICLE_BY_SPEED),
                             vehicleQuality="2", vehicle_minSize="2.0",
                             vehicle_exaggeration="2.0")
    vs = ET.SubElement(vehicles, "colorScheme", name="by speed", interpolated="1")
    for threshold, colour in SPEED_COLOURS:
        ET.SubElement(vs, "entry", color=colour, threshold=repr(threshold))
    return sc


def write_settings(path: Path, config_settings: Path | None = None,
                   delay_ms: float | None = None) -> Path:
    """Write the view settings to ``path``: the config's own file with our colour scheme in
    place of its scheme, and ``delay_ms`` (when given) as sumo-gui's delay."""
    root = ET.Element("viewsettings")
    if config_settings is not None and Path(config_settings).is_file():
        try:
            theirs = ET.parse(config_settings).getroot()
        except ET.ParseError as exc:
            raise ValueError(f"{config_settings}: not a readable gui-settings-file ({exc})") \
                from exc
        for child in theirs:
            if child.tag != "scheme" and not (child.tag == "delay" and delay_ms is not None):
                root.append(child)
    root.insert(0, scheme())
    if delay_ms is not None:
        ET.SubElement(root, "delay", value=repr(float(delay_ms)))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return path


def show_network(net: Path, settings: Path, screenshot: Path | None = None,
                 window: tuple[int, int] = WINDOW_SIZE) -> Path | None:
    """Open ``net`` in sumo-gui coloured by IRI.  With ``screenshot``, take a picture of the
    view into that PNG through TraCI and close again; else wait until the window is closed."""
    import subprocess

    from ..network import sumo_binary
    cmd = [sumo_binary("sumo-gui"), "-n", str(net), "-g", str(settings),
           "--window-size", f"{window[0]},{window[1]}", "--no-step-log", "true"]
    if screenshot is None:
        subprocess.run(cmd, check=False)
        return None
    import traci
    traci.start(cmd + ["--start", "true", "--quit-on-end", "true", "--end", "10"],
                label=f"iri_show_{id(cmd)}")
    try:
        for _ in range(SETTLE_STEPS):  # let the window draw the network once
            traci.simulationStep()
        traci.gui.screenshot("View #0", str(Path(screenshot).resolve()))
        traci.simulationStep()  # sumo-gui takes the picture at the end of a step
    finally:
        traci.close()
    return Path(screenshot)


__all__ = ["SETTINGS_FILE", "scheme", "write_settings", "show_network", "IRI_COLOURS",
           "SPEED_COLOURS"]
