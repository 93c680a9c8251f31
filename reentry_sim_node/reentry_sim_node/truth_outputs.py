"""The plant's truth outputs in the contract's frames (ECEF ``earth``, body ``base_link``)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

from reentry_common.frames import body_axes, eci_to_ecef, quaternion_from_axes, rotate_inverse

from .dynamics import EntryDynamics, FlightPoint

__all__ = ["TruthOutputs", "truth_outputs"]


@dataclass(frozen=True)
class TruthOutputs:
    flight: FlightPoint
    position_ecef_m: tuple[float, float, float]
    orientation_xyzw: tuple[float, float, float, float]  # base_link in earth
    velocity_body_mps: tuple[float, float, float]  # Earth-relative velocity in base_link
    specific_force_body_mps2: tuple[float, float, float]  # aerodynamic acceleration in base_link


def truth_outputs(dynamics: EntryDynamics, t: float, state: Sequence[float], bank_rad: float,
                  point_and_aero=None) -> TruthOutputs:
    """Truth state of ``state`` (ECI) at time ``t`` with the bank held, as the topics carry it.

    ``point_and_aero``: ``dynamics.flight_point_and_aero_acceleration(t, state, bank_rad)`` if the
    caller has it already.
    """
    earth = dynamics.earth
    fp, aero_eci = point_and_aero or dynamics.flight_point_and_aero_acceleration(t, state, bank_rad)
    w = earth.rotation_rate_rps
    r_eci = state[0:3]
    v_rel_eci = (state[3] + w * state[1], state[4] - w * state[0], state[5])
    r = eci_to_ecef(earth, t, r_eci)
    v = eci_to_ecef(earth, t, v_rel_eci)
    f = eci_to_ecef(earth, t, aero_eci)
    lat, lon = fp.latitude_rad, fp.longitude_rad
    up = (math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat))
    q = quaternion_from_axes(*body_axes(v, up, fp.alpha_rad, bank_rad))
    return TruthOutputs(
        flight=fp,
        position_ecef_m=r,
        orientation_xyzw=q,
        velocity_body_mps=rotate_inverse(q, v),
        specific_force_body_mps2=rotate_inverse(q, f),
    )
