"""SUMO's 1000 m times next to the pure model's and the paper's Table 2."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..model.response import stepped_times


def compare(result, tables=None) -> pd.DataFrame:
    """One row per vehicle: IRI, pedal, SUMO's time, the pure model's, the paper's."""
    s = result.scenario
    tt = result.travel_times
    models = [s.model_for_type(t) for t in tt["vehicle_type"]]
    iri = tt["iri_mean_m_per_km"].to_numpy(float)
    pedal = tt["pedal_force_N"].to_numpy(float)
    pure = stepped_times(models, iri, pedal, s.step_length_s) if len(tt) else np.array([])
    out = pd.DataFrame({"vehicle_id": tt["vehicle_id"], "preset": s.vehicle.preset,
                        "iri_m_per_km": iri, "pedal_force_N": pedal,
                        "sumo_s": tt["travel_time_s"].to_numpy(float), "model_s": pure})
    out["sumo_minus_model_s"] = out["sumo_s"] - out["model_s"]
    if tables is not None:
        diag = tables.table2[tables.table2["is_diagonal"]][
            ["iri_m_per_km", "pedal_force_N", "paper_s", "text_s"]]
        out = out.merge(diag, on=["iri_m_per_km", "pedal_force_N"], how="left")
    return out.sort_values(["iri_m_per_km", "pedal_force_N"]).reset_index(drop=True)
