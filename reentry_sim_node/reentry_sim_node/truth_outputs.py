"""The plant's truth outputs in the contract's frames (ECEF ``earth``, body ``base_link``)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from reentry_common.earth import gravity_eci
from reentry_common.frames import body_rotation, eci_to_ecef

from .dynamics import EntryDynamics, FlightPoint

__all__ = ["TruthOutputs", "truth_outputs"]


@dataclass(frozen=True)
class TruthOutputs:
    flight: FlightPoint
    position_ecef_m: tuple[float, float, float]
    orientation_xyzw: tuple[float, float, float, float]  # base_link in earth
    velocity_body_mps: tuple[float, float, float]  # Earth-relative velocity in base_link
    specific_force_body_mps2: tuple[float, float, float]  # aerodynamic acceleration in base_link


def truth_outputs(dynamics: EntryDynamics, t: float, state: Sequence[float], bank_rad: float) -> TruthOutputs:
    """Truth state of ``state`` (ECI) at time ``t`` with the bank held, as the topics carry it."""
    earth = dynamics.earth
    fp = dynamics.flight_point(t, state, bank_rad)
    w = earth.rotation_rate_rps
    r_eci = state[0:3]
    v_rel_eci = (state[3] + w * state[1], state[4] - w * state[0], state[5])
    gx, gy, gz = gravity_eci(earth, *r_eci)
    d = dynamics.derivatives(state, math.cos(bank_rad), math.sin(bank_rad))
    aero_eci = (d[3] - gx, d[4] - gy, d[5] - gz)
    r = eci_to_ecef(earth, t, r_eci)
    v = eci_to_ecef(earth, t, v_rel_eci)
    f = eci_to_ecef(earth, t, aero_eci)
    lat, lon = fp.latitude_rad, fp.longitude_rad
    up = (math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat))
    rot = body_rotation(v, up, fp.alpha_rad, bank_rad)
    inv = rot.inv()
    return TruthOutputs(
        flight=fp,
        position_ecef_m=tuple(float(c) for c in r),
        orientation_xyzw=tuple(float(c) for c in rot.as_quat()),
        velocity_body_mps=tuple(float(c) for c in inv.apply(np.asarray(v))),
        specific_force_body_mps2=tuple(float(c) for c in inv.apply(np.asarray(f))),
    )
