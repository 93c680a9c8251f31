"""The Shuttle-style reference drag profile: heat-rate quadratic, constant drag, transition (thesis 3.2-3.4).

Drag versus Earth-relative speed, from the entry speed down to the terminal point::

    V >= V2        heat rate (HR):   D = C1 + C2 v + C3 v^2      v = V / 1000 (km/s)   thesis eq. 70
    V3 <= V < V2   constant drag (CD): D = D0                                            thesis eq. 73
    V < V3         transition (TR):  D = Df + c (E - Ef)         E = V^2/2 + g0 h        thesis eq. 74

* The quadratic passes through the drag of the constant heat-flux curve at q_ref
  (heat_rate_reference_wpm2, 600 kW/m^2; the thesis 500) at
  the entry speed Va, at Vc = 5000 m/s and at their mean (thesis eq. 69-72).
* D0 is the middle of the corridor where it is narrowest between Vc and V3 = 2000 m/s, between
  the ceiling and min(dynamic pressure, load factor) (thesis L1545-L1556).
* V2 is where the quadratic meets D0 (the root on the branch where drag rises as speed falls).
* (Vf, Df, Ef) is the terminal point: the triggered Mach at the target altitude (26 km, Mach 1.5),
  with the thesis' checks that it lies above the ceiling and not above D0 (thesis L1577-L1591).
* c starts as the slope from (E3, D0) at V3 to (Ef, Df) (thesis eq. 75).

The transition is flown in energy: guidance evaluates ``Df + c (E - Ef)`` with the navigated
energy (the Shuttle form, notes), instead of tabulating D against V (thesis L1597-L1611);
along the reference the two are the same curve.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from reentry_common.atmosphere import US76Atmosphere

from .drag_model import DragModel, GuidanceCorridor, specific_energy_jpkg
from .parameters import GuidanceParameters
from .range_prediction import constant_drag_range_m, quadratic_range_m, transition_range_m

__all__ = [
    "TerminalPoint",
    "ReferenceProfile",
    "terminal_point",
    "heat_rate_quadratic",
    "narrowest_corridor_drag",
    "heat_rate_junction_speed",
    "build_reference_profile",
]


@dataclass(frozen=True)
class TerminalPoint:
    """The end of the reference: the triggered Mach at the terminal altitude."""

    speed_mps: float
    altitude_m: float
    drag_mps2: float
    energy_jpkg: float
    mach: float
    altitude_moved: bool  # True if the thesis' corridor check had to move the altitude

    def with_drag(self, drag_mps2: float) -> "TerminalPoint":
        """This point with another terminal drag (``dataclasses.replace`` without its field introspection:
        the guidance adapts the terminal drag every step)."""
        return TerminalPoint(self.speed_mps, self.altitude_m, drag_mps2, self.energy_jpkg, self.mach,
                             self.altitude_moved)


@dataclass(frozen=True)
class ReferenceProfile:
    """One state of the reference profile (immutable; correction makes new ones with ``replace``)."""

    c1: float  # [m/s^2]
    c2: float  # [m/s^2 per km/s]
    c3: float  # [m/s^2 per (km/s)^2]
    constant_drag_mps2: float  # D0
    heat_rate_junction_speed_mps: float  # V2: where the quadratic meets D0 (moves with the corrections)
    constant_drag_end_speed_mps: float  # V3
    transition_slope: float  # c [1/m]
    terminal: TerminalPoint

    def replace(self, **changes) -> "ReferenceProfile":
        """``dataclasses.replace(self, **changes)`` without the ``__init__`` round trip (the guidance makes
        ~6 per step; the class has no ``__post_init__``): the same object, about four times cheaper."""
        if not changes.keys() <= _PROFILE_FIELDS:
            raise TypeError(f"ReferenceProfile has no field(s) {sorted(changes.keys() - _PROFILE_FIELDS)}")
        new = object.__new__(ReferenceProfile)
        new.__dict__.update(self.__dict__, **changes)
        return new

    def heat_rate_drag_mps2(self, speed_mps: float) -> float:
        v = speed_mps / 1000.0
        return self.c1 + self.c2 * v + self.c3 * v * v

    def transition_drag_mps2(self, energy_jpkg: float) -> float:
        t = self.terminal
        return t.drag_mps2 + self.transition_slope * (energy_jpkg - t.energy_jpkg)

    def constant_drag_end_energy(self, drag_model: DragModel) -> float:
        """E3: energy at V3 on the constant-drag level (altitude where D(V3, h) = D0)."""
        v3 = self.constant_drag_end_speed_mps
        return specific_energy_jpkg(v3, drag_model.altitude_for_drag(v3, self.constant_drag_mps2))

    def transition_range_m(self, energy_jpkg: float) -> float:
        t = self.terminal
        return transition_range_m(energy_jpkg, t.energy_jpkg, t.drag_mps2, self.transition_slope)

    def predicted_range_m(self, speed_mps: float, energy_jpkg: float, transition_start_energy_jpkg: float) -> float:
        """Range along the reference from the current speed (and energy, in the transition) to the end."""
        v2, v3 = self.heat_rate_junction_speed_mps, self.constant_drag_end_speed_mps
        if speed_mps <= v3:
            return self.transition_range_m(energy_jpkg)
        r = self.transition_range_m(transition_start_energy_jpkg)
        r += constant_drag_range_m(v3, min(speed_mps, v2), self.constant_drag_mps2)
        if speed_mps > v2:
            r += quadratic_range_m(self.c1, self.c2, self.c3, v2, speed_mps)
        return r



_PROFILE_FIELDS = frozenset(f.name for f in fields(ReferenceProfile))

def terminal_point(
    drag_model: DragModel, corridor: GuidanceCorridor, mach: float, altitude_m: float, constant_drag_mps2: float
) -> TerminalPoint:
    """The terminal point and the thesis' corridor checks (L1577-L1591).

    If its drag is not above the ceiling or is above D0, the altitude is moved (the Mach is
    imposed by the parachute) to where the drag is the mean of D0 and the ceiling drag.
    """
    atm: US76Atmosphere = drag_model.atmosphere

    def point(h):
        v = mach * atm.density_and_speed_of_sound(h)[1]
        return v, drag_model.drag_mps2(v, h)

    v, d = point(altitude_m)
    moved = False
    if not (corridor.ceiling_at(v) < d <= constant_drag_mps2):
        moved = True
        h = altitude_m
        for _ in range(20):  # fixed point: the speed of Mach M depends on the altitude
            v, _ = point(h)
            target = 0.5 * (constant_drag_mps2 + corridor.ceiling_at(v))
            h = drag_model.altitude_for_drag(v, target)
        altitude_m = h
        v, d = point(h)
    return TerminalPoint(v, altitude_m, d, specific_energy_jpkg(v, altitude_m), mach, moved)


def heat_rate_quadratic(
    drag_model: DragModel, entry_speed_mps: float, end_speed_mps: float, heat_flux_wpm2: float
) -> tuple[float, float, float]:
    """(C1, C2, C3) through the constant-heat-flux drag at Va, (Va + Vc)/2 and Vc (thesis eq. 69-72)."""
    speeds = [entry_speed_mps, 0.5 * (entry_speed_mps + end_speed_mps), end_speed_mps]
    drags = [drag_model.drag_at_heat_flux(v, heat_flux_wpm2) for v in speeds]
    vk = np.array(speeds) / 1000.0
    c3, c2, c1 = np.linalg.solve(np.vander(vk, 3), np.array(drags))  # Vandermonde system (eq. 72)
    return float(c1), float(c2), float(c3)


def narrowest_corridor_drag(corridor: GuidanceCorridor, v_high: float, v_low: float, step: float) -> float:
    """D0 = middle of the corridor at its narrowest point in [v_low, v_high] (thesis L1545-L1553)."""
    speeds = np.arange(v_high, v_low - 0.5 * step, -step)
    upper = np.interp(speeds, corridor.velocity_mps, corridor.pressure_load_drag_mps2)
    ceiling = np.interp(speeds, corridor.velocity_mps, corridor.ceiling_drag_mps2)
    i = int(np.argmin(upper - ceiling))
    return float(0.5 * (upper[i] + ceiling[i]))


def heat_rate_junction_speed(
    c1: float, c2: float, c3: float, drag_mps2: float, v_low: float, v_high: float, fallback: float
) -> float:
    """V2: the speed in [v_low, v_high] where the quadratic equals ``drag`` with dD/dV < 0 (design note 2.5).

    Roots of ``C3 v^2 + C2 v + (C1 - D) = 0``; without such a root ``fallback`` is returned.
    """
    a, b, c = c3, c2, c1 - drag_mps2
    roots = []
    if abs(a) < 1e-12:
        if b != 0.0:
            roots = [-c / b]
    else:
        disc = b * b - 4.0 * a * c
        if disc >= 0.0:
            s = math.sqrt(disc)
            q = -0.5 * (b + math.copysign(s, b))  # stable quadratic formula
            roots = [q / a] + ([c / q] if q != 0.0 else [])
    good = [1000.0 * r for r in roots if v_low <= 1000.0 * r <= v_high and (b + 2.0 * a * r) < 0.0]
    return max(good) if good else fallback


def build_reference_profile(
    params: GuidanceParameters,
    drag_model: DragModel,
    corridor: GuidanceCorridor,
    entry_speed_mps: float,
    terminal_mach: float,
    terminal_altitude_m: float,
) -> ReferenceProfile:
    """The initial reference profile (thesis 3.2-3.4)."""
    vc = params.heat_rate_fit_end_speed_mps
    v3 = params.constant_drag_end_speed_mps
    c1, c2, c3 = heat_rate_quadratic(drag_model, entry_speed_mps, vc, params.heat_rate_reference_wpm2)
    d0 = narrowest_corridor_drag(corridor, vc, v3, params.constant_drag_search_step_mps)
    v2 = heat_rate_junction_speed(c1, c2, c3, d0, v3, entry_speed_mps, fallback=vc)
    term = terminal_point(drag_model, corridor, terminal_mach, terminal_altitude_m, d0)
    profile = ReferenceProfile(c1, c2, c3, d0, v2, v3, 1.0, term)
    e3 = profile.constant_drag_end_energy(drag_model)
    slope = (d0 - term.drag_mps2) / (e3 - term.energy_jpkg)  # thesis eq. 75
    slope = min(params.transition_slope_max, max(params.transition_slope_min, slope))
    return profile.replace(transition_slope=slope)
