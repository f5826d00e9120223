"""Vehicle-hours and fuel from SUMO's own outputs (offline: XML in, tables out; no libsumo).

With ``output.trips`` a run asks SUMO for
- the tripinfo output, unfinished trips included (a vehicle still driving at the end counts
  its time so far), and
- edge-based emission output (``edgeData type="emissions"``), one per vehicle type and one
  for all, with fuel by volume (``--emissions.volumetric-fuel``: ml; the tables give litres;
  SUMO's emission model computes it from each vehicle's speed and acceleration every step),

and turns them into ``trips_by_type.csv`` (vehicles, vehicle-hours, distance, fuel per vehicle
type) and ``fuel_by_edge.csv`` (fuel per vehicle type and edge, with the edge's IRI), which
the roughness fuel adjustment in :mod:`sumo_mobility.studies.prioritize` needs.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

import pandas as pd

TRIPINFO = "tripinfo.xml"
#: with --emissions.volumetric-fuel SUMO writes fuel in ml (checked here: a car in the urban
#: corridor comes to about 10 l/100 km in these units divided by 1000)
L_PER_SUMO_FUEL = 1e-3
ALL_TYPES = "*"  # the edgeData of every vehicle


def vtype_ids(files) -> list[str]:
    """Vehicle type ids defined in route and additional files (SUMO's default if none)."""
    ids = []
    for f in files:
        for _, el in ET.iterparse(str(f), events=("start",)):
            if el.tag == "vType" and el.get("id") and el.get("id") not in ids:
                ids.append(el.get("id"))
    return ids or ["DEFAULT_VEHTYPE"]


def _edge_file(out_dir: Path, vtype: str) -> Path:
    safe = "all" if vtype == ALL_TYPES else "".join(c if c.isalnum() else "_" for c in vtype)
    return out_dir / f"edge_fuel_{safe}.xml"


def sumo_args(out_dir: Path, route_files, begin_s: float, end_s: float) -> tuple[list, Path]:
    """SUMO options for these outputs, and the additional file they need (written now; the
    caller adds it to the run's other additional files).  It names its outputs relative to
    itself (SUMO reads them so), so that it still holds once the run folder is moved."""
    types = vtype_ids(route_files)
    # one interval over the run; with no end set, SUMO's default: the whole simulation
    period = "" if end_s is None else f' period="{max(end_s - begin_s, 1.0)!r}"'
    lines = ["<additional>"]
    for vt in [ALL_TYPES] + types:
        only = "" if vt == ALL_TYPES else f" vTypes={quoteattr(vt)}"
        lines.append(f'    <edgeData id={quoteattr("fuel_" + vt)} type="emissions"'
                     f'{period} file={quoteattr(_edge_file(out_dir, vt).name)}'
                     f'{only}/>')
    lines.append("</additional>")
    add = out_dir / "edge_fuel.add.xml"
    add.write_text("\n".join(lines) + "\n")
    # every vehicle gets the emissions device (tripinfo's fuel), deterministically: drawn
    # by probability, each draw would shift SUMO's device-equipment random numbers, and a
    # scenario's own probabilistic devices (rerouting, say) would land on other vehicles
    return ["--tripinfo-output", str(out_dir / TRIPINFO),
            "--tripinfo-output.write-unfinished", "true",
            "--device.emissions.probability", "1", "--device.emissions.deterministic", "true",
            "--emissions.volumetric-fuel", "true"], add


def trips_by_type(out_dir: Path, waiting=()) -> pd.DataFrame:
    """Per vehicle type: vehicles that departed, arrived, distance [km], fuel [l], and
    vehicle-hours: trip time plus the wait to depart, and the wait so far of vehicles
    still waiting to be inserted at the end (``waiting``: (type, hours) pairs; in a
    saturated network those are many, and leaving them out would count a network that
    lets fewer vehicles in as faster)."""
    rows = []
    for _, el in ET.iterparse(str(out_dir / TRIPINFO), events=("end",)):
        if el.tag != "tripinfo":
            continue
        em = el.find("emissions")
        rows.append({"vehicle_type": el.get("vType"),
                     "arrived": float(el.get("arrival", "-1")) >= 0,
                     "hours": (float(el.get("duration")) + float(el.get("departDelay", 0.0)))
                     / 3600.0,
                     "km": float(el.get("routeLength", 0.0)) / 1000.0,
                     "fuel_l": float(em.get("fuel_abs")) * L_PER_SUMO_FUEL if em is not None
                     else 0.0})
        el.clear()
    df = pd.DataFrame(rows, columns=["vehicle_type", "arrived", "hours", "km", "fuel_l"])
    out = df.groupby("vehicle_type", sort=True).agg(
        vehicles=("hours", "size"), arrived=("arrived", "sum"), trip_hours=("hours", "sum"),
        distance_km=("km", "sum"), fuel_l=("fuel_l", "sum"))
    w = pd.DataFrame(list(waiting), columns=["vehicle_type", "hours"]).groupby(
        "vehicle_type").agg(waiting_vehicles=("hours", "size"), waiting_hours=("hours", "sum"))
    out = out.join(w, how="outer").fillna(0.0)
    for c in ("vehicles", "arrived", "waiting_vehicles"):
        out[c] = out[c].astype(int)
    out["vehicle_hours"] = out["trip_hours"] + out["waiting_hours"]
    return out.reset_index()[["vehicle_type", "vehicles", "arrived", "waiting_vehicles",
                              "trip_hours", "waiting_hours", "vehicle_hours", "distance_km",
                              "fuel_l"]]


def fuel_by_edge(out_dir: Path, iri: pd.Series) -> pd.DataFrame:
    """Fuel [l] per vehicle type (``*``: all) and edge, with the edge's IRI [m/km]."""
    rows = []
    for path in sorted(out_dir.glob("edge_fuel_*.xml")):
        for _, el in ET.iterparse(str(path), events=("start",)):
            if el.tag == "interval":
                vt = el.get("id", "")[len("fuel_"):]
            elif el.tag == "edge" and el.get("fuel_abs") is not None:
                rows.append({"vehicle_type": vt, "edge_id": el.get("id"),
                             "fuel_l": float(el.get("fuel_abs")) * L_PER_SUMO_FUEL})
    df = pd.DataFrame(rows, columns=["vehicle_type", "edge_id", "fuel_l"])
    df = df.groupby(["vehicle_type", "edge_id"], sort=True, as_index=False)["fuel_l"].sum()
    df["iri_m_per_km"] = iri.reindex(df["edge_id"]).to_numpy(float)
    return df
