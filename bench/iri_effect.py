"""What roughness does in each mode, from real SUMO runs, next to the field studies.

Run: python bench/iri_effect.py [--seeds 4] [--quick]

On `networks/iri_test_road` (a 1 km approach, then a 5 km test section, then an exit;
one road at 100 km/h and one at 50 km/h), one default SUMO vehicle a minute for an
hour, with the test section at IRI 1, 2, 3 and 4 m/km:

- the free-flow speed slope [km/h per m/km] of the physical mode (TARGET within the
  field band −0.84 … −0.48), at 50 km/h and per vehicle class (printed);
- a car's wheel energy rise per m/km at a held speed of 56 and of 100 km/h (TARGET
  1-3 % each, NCHRP Report 720), and in free flow, where the slower driver also saves
  drag (printed);
- the same free-flow slope for each paper reading (printed, no target);
- base preservation: `urban_corridor` and `bologna_acosta` with every edge at the
  reference IRI against `--plain`, over paired seeds (TARGET lines of issue 10, point 5).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from sumo_mobility import scenario, simulation  # noqa: E402
from sumo_mobility.simulation import runner  # noqa: E402

NET = REPO / "networks" / "iri_test_road" / "iri_test_road.net.xml"
LEVELS = (1.0, 2.0, 3.0, 4.0)
FIELD_BAND = (-0.84, -0.48)  # km/h per m/km: the panel study and Wang et al. (issue 10)
ENERGY_BAND = (1.0, 3.0)  # % per m/km at a held speed: NCHRP Report 720 (issue 10)
CLASSES = {"car": "passenger", "light_truck": "delivery", "bus": "bus",
           "heavy_truck": "truck"}


def routes(folder: Path, road: str, vclass: str, extra: str = "") -> Path:
    path = folder / f"{road}_{vclass}_{abs(hash(extra))}.rou.xml"
    path.write_text(f"""<routes>
    <vType id="v" vClass="{vclass}" {extra}/>
    <flow id="f" type="v" begin="0" end="3600" period="60" from="{road}_approach"
          to="{road}_exit" departSpeed="0"/>
</routes>
""")
    return path


def run_road(rou: Path, road: str, iri: float, preset: str, seed: int, overrides=None):
    raw = {"name": f"{road}_{preset}_{iri:g}", "sumo": {"net": str(NET), "routes": [str(rou)],
                                                        "end_s": 4500, "seed": seed},
           "iri": {"override": {f"{road}_test": iri}},
           "vehicle": {"preset": preset, "overrides": overrides or {}},
           "pedal": {"mode": "driver"},
           "corridors": [{"name": "test", "edges": [f"{road}_test"]}],
           "rerun": {"mode": "off"}}
    return simulation.run(scenario.from_dict(raw, REPO), None)


def free_flow_kmh(r) -> float:
    tt = r.travel_times
    return 3.6 * tt["length_m"].sum() / tt["travel_time_s"].sum()


def energy_MJ_per_km(r, road: str) -> float:
    e = r.tables["energy_by_edge"]
    row = e[e["edge_id"] == f"{road}_test"]
    return float(row["wheel_energy_MJ"].sum() / row["vehicle_km"].sum())


def slope(levels, values) -> float:
    return float(np.polyfit(levels, values, 1)[0])


def speed_slope(folder, road, vclass, preset, seeds, extra="") -> tuple[float, list]:
    rou = routes(folder, road, vclass, extra)
    speeds = [np.mean([free_flow_kmh(run_road(rou, road, i, preset, s)) for s in seeds])
              for i in LEVELS]
    return slope(LEVELS, speeds), speeds


def energy_rise(folder, road, hold_kmh, seeds, *, held: bool) -> tuple[float, list]:
    extra = (f'maxSpeed="{hold_kmh / 3.6:.4f}" sigma="0" speedDev="0"' if held else "")
    rou = routes(folder, road, "passenger", extra)
    # at a held speed the driver must not slow down: only the rolling resistance acts
    overrides = {"speed_drop_per_iri": 0.0, "arvmax_mm_s": 2000.0} if held else None
    e = [np.mean([energy_MJ_per_km(run_road(rou, road, i, "physical", s, overrides), road)
                  for s in seeds]) for i in LEVELS]
    return 100.0 * slope(LEVELS, e) / e[0], e


def target(name, value, lo, hi, unit="") -> str:
    ok = lo <= value <= hi
    return (f"TARGET {name}: measured {value:.3f}{unit}, target {lo:g} .. {hi:g}{unit}, "
            f"{'met' if ok else 'missed'}")


def base_preservation(seeds) -> list[str]:
    lines = []
    for name in ("urban_corridor", "bologna_acosta"):
        path = REPO / "scenarios" / f"{name}.toml"
        rows = {"plain": [], "model": []}
        t0 = time.perf_counter()
        for seed in seeds:
            for kind in rows:
                sets = [f"sumo.seed={seed}", "rerun.mode='off'", "vehicle.preset='physical'",
                        "iri.uniform_m_per_km=1.0"]
                s = runner.resolve(path, sets, plain=kind == "plain")
                s = scenario.with_changes(s, vehicle_types=tuple(
                    (t, scenario.VehicleSpec("physical", spec.overrides))
                    for t, spec in s.vehicle_types))
                r = simulation.run(s, None)
                rows[kind].append((r.corridor_summary.set_index("corridor"), r.stats))
        print(f"\n{name}: every edge at IRI 1.0 (the reference), physical mode vs --plain, "
              f"seeds {list(seeds)} ({time.perf_counter() - t0:.0f} s)")
        for corridor in rows["plain"][0][0].index:
            for fig in ("mean_s", "p85_s"):
                plain = np.array([c.loc[corridor, fig] for c, _ in rows["plain"]])
                model = np.array([c.loc[corridor, fig] for c, _ in rows["model"]])
                diff = 100.0 * abs(model.mean() - plain.mean()) / plain.mean()
                spread = 100.0 * plain.std(ddof=1) / plain.mean() if len(seeds) > 1 else 0.0
                tol = max(2.0, spread)
                print(f"  {corridor} {fig}: plain {plain.mean():.2f} s, model {model.mean():.2f}"
                      f" s, |diff| {diff:.3f} %, plain's seed spread {spread:.2f} %")
                lines.append(f"TARGET base_{name}_{corridor}_{fig}: measured {diff:.3f} %, "
                             f"target <= {tol:.2f} %, {'met' if diff <= tol else 'missed'}")
        for key in ("departed", "arrived"):
            p = sum(st[key] for _, st in rows["plain"])
            m = sum(st[key] for _, st in rows["model"])
            d = 100.0 * abs(m - p) / p
            print(f"  {key}: plain {p}, model {m}")
            lines.append(f"TARGET base_{name}_{key}: measured {d:.3f} %, target <= 1 %, "
                         f"{'met' if d <= 1 else 'missed'}")
        for key in ("teleports", "collisions"):
            p = sum(st[key] for _, st in rows["plain"])
            m = sum(st[key] for _, st in rows["model"])
            print(f"  {key}: plain {p}, model {m}")
            lines.append(f"TARGET base_{name}_{key}: measured {m}, target <= {p} (plain), "
                         f"{'met' if m <= p else 'missed'}")
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=4, help="paired seeds for each figure")
    ap.add_argument("--quick", action="store_true", help="skip the base-preservation runs")
    args = ap.parse_args(argv)
    seeds = tuple(range(1, args.seeds + 1))
    out = []
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        print(f"Free-flow speed on the 5 km test section [km/h] at IRI {list(LEVELS)}, "
              f"seeds {list(seeds)}, one default SUMO vehicle a minute")
        b, v = speed_slope(folder, "fast", "passenger", "physical", seeds)
        print(f"  physical, car, 100 km/h: {np.round(v, 2).tolist()} -> slope {b:.3f}")
        out.append(target("free_flow_slope_100kmh_km_h_per_m_km", b, *FIELD_BAND))
        b50, v = speed_slope(folder, "slow", "passenger", "physical", seeds)
        print(f"  physical, car, 50 km/h: {np.round(v, 2).tolist()} -> slope {b50:.3f}")
        for cls, vclass in CLASSES.items():
            if cls == "car":
                continue
            bc, v = speed_slope(folder, "fast", vclass, "physical", seeds)
            print(f"  physical, {cls} (vClass {vclass}), 100 km/h road: "
                  f"{np.round(v, 2).tolist()} -> slope {bc:.3f}")
        for preset in ("paper", "settling47", "distance"):
            for road, kmh in (("fast", 100), ("slow", 50)):
                bp, v = speed_slope(folder, road, "passenger", preset, seeds)
                print(f"  paper reading {preset}, car, {kmh} km/h: {np.round(v, 2).tolist()} "
                      f"-> slope {bp:.3f} (no target)")
        print("\nCar's wheel energy on the test section [MJ/km] at IRI "
              f"{list(LEVELS)}")
        for kmh, road in ((56, "fast"), (100, "fast")):
            pct, e = energy_rise(folder, road, kmh, seeds, held=True)
            print(f"  held at {kmh} km/h: {np.round(e, 4).tolist()} -> +{pct:.2f} % per m/km")
            out.append(target(f"energy_rise_held_{kmh}kmh_pct_per_m_km", pct, *ENERGY_BAND))
        for road, kmh in (("slow", 50), ("fast", 100)):
            pct, e = energy_rise(folder, road, kmh, seeds, held=False)
            print(f"  free flow, {kmh} km/h road: {np.round(e, 4).tolist()} -> "
                  f"{pct:+.2f} % per m/km (the slower driver also saves drag)")
    if not args.quick:
        out += base_preservation(seeds)
    print()
    for line in out:
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
