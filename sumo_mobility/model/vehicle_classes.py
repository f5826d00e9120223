"""Vehicle classes of the physical mode: cited defaults and SUMO's vClass rule.

Which SUMO vehicles the model drives follows one rule (:data:`VCLASS_RULE`): cars,
light trucks, buses and heavy trucks have physical defaults; motorcycles, mopeds,
bicycles, pedestrians, trams and trains stay with SUMO unless the scenario gives
parameters for them.

Sources of the defaults (each field of :class:`RoadLoadParams`):

- Bodies, tyres and power.
  - car: NREL FASTSim's "2012 Ford Fusion" (``fastsim/resources/vehdb/2012_Ford_Fusion.csv``):
    1,644 kg, Cd 0.393 × 2.12 m² = 0.833 m², Crr 0.007, 130.5 kW, transmission 0.875,
    drive-axle share 0.59, μ 0.7.
  - light_truck: FASTSim's "2020 Chevrolet Colorado 2WD Diesel" (``FASTSim_py_veh_db.csv``):
    2,325 kg, Cd 0.4 × 2.88 m², Crr 0.009, 135 kW, transmission 0.92.
  - heavy_truck: FASTSim's "Line Haul Conv" Class 8 tractor-trailer (``Line_Haul_Conv.yaml``):
    31,978 kg, Cd 0.546 × 10.4 m², Crr 0.0061, 331 kW, transmission 0.97, drive-axle
    share 0.8 (as the file gives it), μ 0.6.
  - bus: NREL ADVISOR's RTS-06 40 ft transit bus (``VEH_RTS06.m``): 12,156 kg curb plus
    1,837 kg of passengers, Cd 0.79 × 7.90 m², Crr 0.00938 (WVU, quoted there). Its
    engine power (205 kW) and drive-axle share (0.65) are typical values, unverified.
  - Unverified, typical values: light truck and bus μ 0.7/0.6, light truck drive-axle
    share 0.6.
- Roughness and rolling resistance, ΔCrr(IRI, v): calibrated so that, at a held speed,
  the tractive energy rises by the fuel percentages that NCHRP Report 720 (Chatti &
  Zaabar, TRB 2012, doi:10.17226/22808) finds per m/km: cars 2.5 % (the middle of its
  2-3 %, about independent of speed); heavy trucks 2 % at 56 km/h and 1 % at 96 km/h.
  These figures are taken as issue 10 quotes the report; we could not check them against
  the report's tables here.  Light trucks take the cars' rate and buses the heavy
  trucks', an assumption of ours.  The form max(IRI − IRI_ref, 0)·(α + β·v²) is
  HDM-4's (a speed-independent term and a speed² term, both scaled by roughness).
- The driver's chosen speed: falls by 0.56 % per m/km, calibrated on Wang, Harvey, Lea &
  Kim (UC Davis / UCPRC 2013, California freeways 2000-2011: −0.48 to −0.64 km/h per
  m/km, midpoint −0.56 at about 100 km/h), validated against the panel of 32 sections
  in "Empirical model of roughness effect on vehicle speed" (−0.84 km/h per m/km).
  Both figures are taken as issue 10 quotes them.
- The roughness speed limit VROUGH = ARVMAX/(a0·IRI): HDM-4's form (Bennett &
  Greenwood, HDM-4 Vol. 4).  ARVMAX 203 mm/s (car), 233 (light truck), 267 (bus, heavy
  truck) and a0 = 0.966 are recalled values we could not verify from a primary source.
- Fuel from wheel energy: average powertrain efficiency 0.25 (petrol car; FASTSim's
  Fusion map peaks at 0.36 × 0.875 = 0.315) and 0.33 (diesel; Line Haul map peak 0.40 ×
  0.97), lower heating values 32.0 MJ/l (petrol) and 35.9 MJ/l (diesel): typical values,
  unverified.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .params import PhysicalParams, RoadLoadParams
from .roadload import G_M_S2

#: SUMO vClass → physical class.  Classes not listed stay with SUMO by default.
VCLASS_RULE = {
    "passenger": "car", "private": "car", "taxi": "car", "evehicle": "car",
    "delivery": "light_truck",
    "truck": "heavy_truck", "trailer": "heavy_truck",
    "bus": "bus", "coach": "bus",
}
#: vClasses that stay with SUMO unless the scenario gives them parameters.
SUMO_ONLY_VCLASSES = ("motorcycle", "moped", "bicycle", "pedestrian", "tram", "rail_urban",
                      "rail", "rail_electric", "rail_fast", "ship", "subway", "cable_car",
                      "aircraft", "wheelchair", "scooter", "drone", "container")

#: NCHRP 720 fuel rise at a held speed [% per m/km] at (speed [km/h], percent) points.
NCHRP720_FUEL_PERCENT = {
    "car": ((56.0, 2.5), (96.0, 2.5)),
    "light_truck": ((56.0, 2.5), (96.0, 2.5)),
    "bus": ((56.0, 2.0), (96.0, 1.0)),
    "heavy_truck": ((56.0, 2.0), (96.0, 1.0)),
}
#: The driver's chosen speed falls by this share per m/km above the reference IRI.
SPEED_DROP_PER_IRI = 0.0056

_BODIES = {
    "car": dict(mass_kg=1644.0, cda_m2=0.393 * 2.12, crr=0.007, power_W=130_500.0,
                drivetrain_efficiency=0.875, driven_axle_share=0.59, tyre_friction=0.7,
                arvmax_mm_s=203.0, powertrain_efficiency=0.25, fuel_lhv_MJ_per_l=32.0),
    "light_truck": dict(mass_kg=2325.0, cda_m2=0.4 * 2.88, crr=0.009, power_W=135_000.0,
                        drivetrain_efficiency=0.92, driven_axle_share=0.6, tyre_friction=0.7,
                        arvmax_mm_s=233.0, powertrain_efficiency=0.33,
                        fuel_lhv_MJ_per_l=35.9),
    "bus": dict(mass_kg=12_156.0 + 1_837.0, cda_m2=0.79 * 7.90, crr=0.00938,
                power_W=205_000.0, drivetrain_efficiency=0.9, driven_axle_share=0.65,
                tyre_friction=0.6, arvmax_mm_s=267.0, powertrain_efficiency=0.33,
                fuel_lhv_MJ_per_l=35.9),
    "heavy_truck": dict(mass_kg=31_978.0, cda_m2=0.546 * 10.4, crr=0.0061, power_W=331_000.0,
                        drivetrain_efficiency=0.97, driven_axle_share=0.8, tyre_friction=0.6,
                        arvmax_mm_s=267.0, powertrain_efficiency=0.33,
                        fuel_lhv_MJ_per_l=35.9),
}
_WHEEL_RADIUS_M = {"car": 0.326, "light_truck": 0.4064, "bus": 0.506, "heavy_truck": 0.506}


def calibrate_rough_crr(p: RoadLoadParams, points) -> tuple[float, float]:
    """(crr_per_iri, crr_v2_per_iri_s2_m2) whose extra load is ``percent`` of R at each speed.

    ``points`` are two (speed [km/h], percent per m/km) pairs; at each, the roughness load
    m·g·ΔCrr is that share of the good road's load m·g·Crr + ½·ρ·CdA·v² (flat road).
    """
    (s1, p1), (s2, p2) = points
    v = np.array([s1, s2]) / 3.6
    weight = p.mass_kg * G_M_S2
    load = weight * p.crr + 0.5 * p.air_density_kg_m3 * p.cda_m2 * v ** 2
    target = np.array([p1, p2]) / 100.0 * load / weight  # ΔCrr per m/km at each speed
    beta = (target[1] - target[0]) / (v[1] ** 2 - v[0] ** 2)
    alpha = target[0] - beta * v[0] ** 2
    return float(alpha), float(beta)


def road_defaults(vehicle_class: str) -> RoadLoadParams:
    """The cited defaults of one class, roughness terms calibrated (see the module doc)."""
    if vehicle_class not in _BODIES:
        raise ValueError(f"unknown vehicle class {vehicle_class!r}; known: {sorted(_BODIES)}")
    p = RoadLoadParams(vehicle_class=vehicle_class, speed_drop_per_iri=SPEED_DROP_PER_IRI,
                       **_BODIES[vehicle_class])
    alpha, beta = calibrate_rough_crr(p, NCHRP720_FUEL_PERCENT[vehicle_class])
    # trucks: the share falls with speed, so β < 0; RoadLoadParams checks that ΔCrr stays
    # >= 0 up to its top speed
    return replace(p, crr_per_iri=alpha, crr_v2_per_iri_s2_m2=beta)


def physical_defaults(vehicle_class: str) -> PhysicalParams:
    """The physical-mode vehicle of one class: the paper's chain on the class's road load."""
    road = road_defaults(vehicle_class)
    return PhysicalParams(wheel_radius_m=_WHEEL_RADIUS_M[vehicle_class], road=road)


def class_of(vclass: str) -> str | None:
    """The physical class of a SUMO vClass, or None where it stays with SUMO."""
    return VCLASS_RULE.get(vclass)


__all__ = ["VCLASS_RULE", "SUMO_ONLY_VCLASSES", "NCHRP720_FUEL_PERCENT", "SPEED_DROP_PER_IRI",
           "calibrate_rough_crr", "road_defaults", "physical_defaults", "class_of"]
