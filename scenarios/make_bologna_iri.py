"""Write bologna_acosta_iri.csv: an IRI for every road edge of the Bologna Acosta network.

No IRI survey of Via Andrea Costa is at hand, so this file is illustrative, not
measured: each road (both directions of a street share one value) draws an IRI from
the per-OSM-way means measured by the LiRA project on Copenhagen's urban roads
(../shared/data/copenhagen_lira_iri/lira_true_iri_per_osm_way.csv), reproducibly with
a fixed seed.  Replace it with your own survey (`sumo-mobility iri from-points`).

Run: python scenarios/make_bologna_iri.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd

HERE = Path(__file__).resolve().parent
DATA = HERE.parent.parent / "shared" / "data"
NET = DATA / "bologna_acosta" / "acosta_buslanes.net.xml"
WAYS = DATA / "copenhagen_lira_iri" / "lira_true_iri_per_osm_way.csv"
SEED = 20261213


def main() -> int:
    sys.path.insert(0, str(HERE.parent))
    from sumo_mobility.network import load_net
    net = load_net(NET)
    measured = pd.read_csv(WAYS)["iri_mean"].to_numpy(float)
    rng = np.random.default_rng(SEED)
    road_iri, rows = {}, []
    for e in sorted(net.getEdges(), key=lambda e: e.getID()):
        road = frozenset((e.getFromNode().getID(), e.getToNode().getID()))
        if road not in road_iri:
            road_iri[road] = float(rng.choice(measured))
        rows.append((e.getID(), round(road_iri[road], 3)))
    out = HERE / "bologna_acosta_iri.csv"
    pd.DataFrame(rows, columns=["edge_id", "iri_m_per_km"]).to_csv(out, index=False)
    print(f"{out}: {len(rows)} edges, {len(road_iri)} roads")
    return 0


if __name__ == "__main__":
    sys.exit(main())
