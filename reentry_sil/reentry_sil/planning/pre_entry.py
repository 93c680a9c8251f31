"""Pre-flight planning: the pre-entry bank sweep (thesis 3.1 and 3.5, L1485-L1488, L1824-L1829; 4.5 stage 2).

For each bank of the grid (default 11 values from 10 to 70 deg) a fast simulation flies the
pre-entry phase with that bank held (the real guidance and controller in the loop, so the
lateral sign logic is the flight one) up to the end of pre-entry (q = 478.8 Pa). There the
guidance predicts the range of its initial reference profile from the current state: the
candidate's score ``R_togo - R_pred``, the range error the in-flight correction would have to
remove. How a bank is then kept depends on the profile (``ProfileLaw.planned_by_closed_loop_flights``):

* **Shuttle-style** (thesis 3.1): the least |score|. Banks within ``pre_entry_sweep_tie_km`` of it are
  ties: the smallest bank of the ties, whose lift is the most vertical and so whose pull-out is the
  gentlest (the least peak heat flux), is flown whole on the ground and kept if that flight meets the
  spec; else the least-error bank. A steep entry scores every bank within a few km, an error the
  correction removes in its first steps, and the least-error bank, often the steepest (70 deg), took
  such entries over the heat-flux limit.
* **Spline** (thesis 4.5 stage 2 picks the bank by simulation): the handover translation zeroes nearly
  every bank's score, so the score cannot choose. The candidates are flown whole on the ground, closed
  loop, from the smallest bank up, and the first whose flight meets the spec is kept (none: the least
  miss). The smallest bank keeps the most lift for the dispersions a Monte Carlo flies; a larger one is
  taken only when the gentler pull-outs leave the vehicle too high to dive onto the profile of a near
  target. Each flown candidate costs one flight (~0.3 s) on top of its ~300 steps of pre-entry.

**Corner flights** (both profiles, issue 13; ``run``, Monte Carlo and sweep cases, not the band search): a bank whose
ground flight meets the spec can still leave no margin for what the ground does not know. The gentlest such bank,
16 deg for a 5500 km target from the IXV's entry point, pulls out so high that a vehicle entering 0.04 deg shallower
cannot dive onto the profile at 90 deg of bank and ends 100-330 km long: 42 of 100 dispersed flights met the spec.
So every bank whose ground flight meets the spec is flown again at two corners (``corner_setups``: entry
flight-path angle, speed and plant lift coefficient all toward a long flight, and all toward a short one, about
2 sigma each of the Monte Carlo's dispersions), and the bank whose worse corner misses least is kept (the smallest
within ``_CORNER_TIE_KM`` of it: the IXV's own target keeps 16 deg, every corner within 2 km). None meets the
spec: the profile's rule. The same 5500 km target then flies 70 deg: 80 of 100. The band search keeps the
cheaper rules (so an accepted target always has a plan whose ground flight met the spec: a corner plan flies
such a bank too). Cost: two flights per bank flown to the spec (IXV: 6 s -> 17 s).

**Aim offset** (both profiles, issue 13): the kept bank's closed-loop ground flight ends some range from the
target's. Where that is more than ``plan_aim_tolerance_km`` (near a band's edge: the range prediction does not see
the vehicle's lag behind a steep profile nor the drag its bank reversals cost once the profile rests on a limit),
the flight is flown again with the longitudinal guidance aimed short of the target by an offset
(``range_aim_offset_km``), found by a secant search on the flown range, then regula falsi once one flight ended
long and one short (``plan_aim_iterations`` flights at most). The offset whose flight meets the spec with the least
range error is kept (the first flight's, 0, among them if it met the spec); none: the least miss of the flights
within the corridor limits. A flight within the tolerance flies no offset (every nominal flight: they end within
1-2 km).

**The band search's rule as a fallback** (``run``, Monte Carlo and sweep cases): the corner rule weighs the banks by
their flights without an aim offset. Where none meets the spec it keeps the least miss, and that bank's profile can
rest on its short-range bounds, so no aim moves it (the seed-131 sweep's case 267, a Shuttle-style target 50 km
beyond its band's near edge: 58 deg, 16.4 km long at every aim from 17 to 200 km), while the cheaper rule, which the
band search flew to the spec at that edge, keeps another (70 deg: 38 km long without an aim, 1.3 km with 28 km).
So a robust plan whose flight misses the spec is planned again by the cheaper rule, kept if that one's flight meets
it: a target the band search accepted is flown with a plan that met the spec on the ground.

The plan carries the ground flight it kept (:attr:`PreEntryPlan.flight`, the kept bank at the kept offset), so a
caller that wants that flight's outcome (the band search) does not fly it again.

A bank too small for the entry lets the vehicle climb back in pre-entry (a skip, "returns in
ceiling", thesis L2288-L2303): such candidates are refused, whatever their range error,
because guidance takes over from an uncontrollable, lofting state; so is a bank whose pre-entry ends
on the climb rule before the pre-entry dynamic pressure (:func:`_pulled_out`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from guidance_node.parameters import GuidanceParameters
from reentry_common.node_parameters import parameter_specs
from reentry_sil.reports.report import closed_loop_terminal
from reentry_sil.runs.direct_loop import FlightSetup, LoopState, fly_closed_loop, fly_pre_entry

__all__ = ["GroundFlight", "SweepCandidate", "PreEntryPlan", "fly_and_report", "plan_pre_entry_bank",
           "with_plan"]

_SLOPE_MIN, _SLOPE_MAX = 0.3, 1.5  # the secant's d(range flown)/d(aim offset), kept within these
_CORNER_TIE_KM = 2.0  # banks whose worse corner misses within this of the least are ties: the smallest is kept
_AIM_OFFSET_MAX_KM = parameter_specs(GuidanceParameters)["range_aim_offset_km"].maximum  # and minus it


@dataclass(frozen=True)
class GroundFlight:
    """A whole closed-loop flight on the ground: its report terminal and why it stopped."""

    terminal: dict
    stop_reason: str

    @property
    def meets_spec(self) -> bool:
        return bool(self.terminal["meets_spec"])

    @property
    def range_error_m(self) -> float:
        return 1000.0 * self.terminal["errors"]["range_km"]


def fly_and_report(setup: FlightSetup, bank_rad: float | None = None, start: LoopState | None = None) -> GroundFlight:
    """The whole closed-loop flight of ``setup`` (the planner's: on the ground, or a corner of it) at ``bank_rad`` from
    the start, or on from a pre-entry ``start`` (consumed: flown on in place), with its report terminal."""
    r = fly_closed_loop(setup, pre_entry_bank_rad=bank_rad, start=start)
    return GroundFlight(closed_loop_terminal(setup, r), r.stop_reason)


@dataclass(frozen=True)
class SweepCandidate:
    bank_rad: float
    range_error_m: float  # the profile's score: R_togo - R_pred at the end of pre-entry (nan: never ended)
    handover_speed_mps: float
    handover_time_s: float
    climbed: bool  # the flight-path angle turned positive during pre-entry (a skip)
    flown_miss_m: float = math.nan  # miss distance of its whole ground flight (nan: not flown)
    flown_range_error_m: float = math.nan  # range flown less the target's, of that flight
    flown_meets_spec: bool = False
    corner_miss_m: float = math.nan  # the worse miss distance of its two corner flights (nan: not flown)


@dataclass(frozen=True)
class AimTry:
    offset_km: float
    range_error_m: float  # range flown less the target's
    meets_spec: bool
    flight: GroundFlight | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class PreEntryPlan:
    bank_rad: float
    candidates: tuple[SweepCandidate, ...]
    aim_offset_km: float = 0.0  # range_aim_offset_km of the flight
    aim_tries: tuple[AimTry, ...] = ()  # the ground flights of the aim-offset search (none: within tolerance)
    # The ground flight of the kept bank at the kept offset (None: ``aim`` False and the rule did not fly it).
    flight: GroundFlight | None = field(default=None, compare=False, repr=False)

    @property
    def chosen(self) -> SweepCandidate:
        return next(c for c in self.candidates if c.bank_rad == self.bank_rad)

    def parameters(self) -> dict[str, float]:
        """The guidance parameters the plan sets (``guidance_node``)."""
        return {"pre_entry_bank_deg": math.degrees(self.bank_rad), "range_aim_offset_km": self.aim_offset_km}


def with_plan(setup: FlightSetup, plan: PreEntryPlan) -> FlightSetup:
    """The setup flying the plan's aim offset (its bank: ``fly_closed_loop(..., pre_entry_bank_rad=plan.bank_rad)``)."""
    return setup.with_parameters(guidance=replace(setup.nodes.guidance, range_aim_offset_km=plan.aim_offset_km))


def plan_pre_entry_bank(setup: FlightSetup, aim: bool = True, robust: bool = True) -> PreEntryPlan:
    """Sweep the pre-entry bank and keep one by the profile's rule (``robust``: with its corner flights), then
    (``aim``) the aim offset (module docstring). Flown on the ground's view of the run
    (:meth:`FlightSetup.on_the_ground`), with no aim offset."""
    setup = setup.on_the_ground().with_parameters(guidance=replace(setup.nodes.guidance, range_aim_offset_km=0.0))
    plan = _planned(setup, aim, robust)
    if aim and robust and not plan.flight.meets_spec:  # the band search's rule, which accepted the target
        cheap = _planned(setup, aim, robust=False)
        if cheap.flight.meets_spec:
            return cheap
    return plan


def _planned(setup: FlightSetup, aim: bool, robust: bool) -> PreEntryPlan:
    """:func:`plan_pre_entry_bank` by one rule, on a ground setup with no aim offset."""
    plan, unflown = _bank_plan(setup, robust)
    if not aim:
        return plan
    chosen, flight = plan.chosen, plan.flight
    if flight is None:  # the Shuttle-style rule's least-error bank: flown on from its pre-entry
        flight = fly_and_report(setup, start=unflown)
        chosen = replace(chosen, flown_range_error_m=flight.range_error_m, flown_meets_spec=flight.meets_spec)
    tries = _aim_search(setup, plan.bank_rad, chosen)
    best = _kept_aim((AimTry(0.0, chosen.flown_range_error_m, chosen.flown_meets_spec, flight),) + tries)
    return replace(plan, aim_offset_km=best.offset_km, aim_tries=tries, flight=best.flight)


def _kept_aim(tries: tuple[AimTry, ...]) -> AimTry:
    """Of the aim tries (the first: offset 0), the one flown to the spec with the least range error; none: the least
    miss distance of those within the corridor limits (none: the first)."""
    met = [a for a in tries if a.meets_spec]
    if met:
        return min(met, key=lambda a: abs(a.range_error_m))
    inside = [a for a in tries if a.flight is not None and not a.flight.terminal.get("limits_exceeded")]
    return min(inside, key=lambda a: a.flight.terminal["errors"]["miss_distance_km"]) if inside else tries[0]


def _aim_search(setup: FlightSetup, bank_rad: float, chosen: SweepCandidate) -> tuple[AimTry, ...]:
    """The ground flights of the aim-offset search (module docstring): a secant on the range flown against the
    offset from the kept bank's flight (offset 0), its slope kept within [``_SLOPE_MIN``, ``_SLOPE_MAX``]; once one
    flight ended long and one short, the next offset interpolates between the long and the short flight nearest the
    target's range (regula falsi), so it stays inside that bracket (the range flown is not linear in the aim: a secant
    from the two latest flights overshot, and a near-edge target 57 km long was left 10 km long after 3 flights)."""
    g = setup.nodes.guidance
    tolerance_m, bound_m = 1000.0 * g.plan_aim_tolerance_km, 1000.0 * _AIM_OFFSET_MAX_KM
    offset_m, error_m = 0.0, chosen.flown_range_error_m
    flown = [(offset_m, error_m)]  # (offset, range error) of every flight, the first one's included
    tries: list[AimTry] = []
    slope = 1.0
    while abs(error_m) > tolerance_m and len(tries) < g.plan_aim_iterations:
        longs, shorts = [f for f in flown if f[1] > 0.0], [f for f in flown if f[1] < 0.0]
        if longs and shorts:
            (xa, ea), (xb, eb) = min(longs, key=lambda f: f[1]), max(shorts, key=lambda f: f[1])
            new_m = xa + ea * (xb - xa) / (ea - eb)
        else:
            new_m = min(bound_m, max(-bound_m, offset_m + error_m / slope))
        if new_m == offset_m:
            break  # at the bound already: no flight farther along
        aimed = setup.with_parameters(guidance=replace(g, range_aim_offset_km=new_m / 1000.0))
        flight = fly_and_report(aimed, bank_rad)
        tries.append(AimTry(new_m / 1000.0, flight.range_error_m, flight.meets_spec, flight))
        slope = min(_SLOPE_MAX, max(_SLOPE_MIN, (error_m - tries[-1].range_error_m) / (new_m - offset_m)))
        offset_m, error_m = new_m, tries[-1].range_error_m
        flown.append((offset_m, error_m))
    return tuple(tries)


def _bank_plan(setup: FlightSetup, robust: bool) -> tuple[PreEntryPlan, LoopState | None]:
    """The pre-entry bank by the profile's rule (module docstring), and the kept bank's pre-entry if the rule did
    not fly it on (the plan's ``flight`` None)."""
    candidates, states = [], {}
    for bank in setup.nodes.guidance.pre_entry_sweep_rad():
        state = fly_pre_entry(setup, bank)
        climbed = any(p.flight_path_angle_rad > 0.0 for p in state.points) or _pulled_out(setup, state, bank)
        if state.handover is None:
            candidates.append(SweepCandidate(bank, math.nan, math.nan, math.nan, climbed))
            continue
        end = state.points[-1]
        candidates.append(SweepCandidate(bank, state.handover.range_error_m, end.speed_mps, end.time_s, climbed))
        states[bank] = state
    valid = [c for c in candidates if math.isfinite(c.range_error_m) and not c.climbed]
    if not valid:
        raise RuntimeError("no pre-entry bank of the sweep reaches the end of pre-entry without climbing")
    if states[valid[0].bank_rad].guidance.law.planned_by_closed_loop_flights or (robust and corner_setups(setup)):
        return _kept_by_ground_flights(setup, candidates, valid, states, robust), None
    best = min(valid, key=lambda c: abs(c.range_error_m))
    tie_m = setup.nodes.guidance.pre_entry_sweep_tie_km * 1000.0
    gentlest = min((c for c in valid if abs(c.range_error_m) <= abs(best.range_error_m) + tie_m),
                   key=lambda c: c.bank_rad)
    if gentlest is not best:
        flight = fly_and_report(setup, start=states[gentlest.bank_rad])
        if flight.meets_spec:
            best = _flown(gentlest, flight)
            candidates = [best if c.bank_rad == best.bank_rad else c for c in candidates]
            return PreEntryPlan(best.bank_rad, tuple(candidates), flight=flight), None
    return PreEntryPlan(best.bank_rad, tuple(candidates)), states[best.bank_rad]


def _flown(c: SweepCandidate, flight: GroundFlight) -> SweepCandidate:
    """The candidate with its whole ground flight's outcome."""
    e = flight.terminal["errors"]
    return replace(c, flown_miss_m=1000.0 * e["miss_distance_km"], flown_range_error_m=flight.range_error_m,
                   flown_meets_spec=flight.meets_spec)


def corner_setups(setup: FlightSetup) -> tuple[FlightSetup, ...]:
    """The plan's two corner flights of a ground setup (module docstring): the long corner (shallower and faster
    entry, more lift than the guidance knows) and the short one (the opposite), by ``plan_corner_*``; none when
    those are all 0."""
    g, plant = setup.nodes.guidance, setup.nodes.plant
    d = (g.plan_corner_flight_path_angle_deg, g.plan_corner_speed_mps, g.plan_corner_lift_coefficient_scale)
    if not any(d):
        return ()
    return tuple(setup.with_parameters(plant=replace(
        plant, entry_flight_path_angle_offset_deg=s * d[0], entry_speed_offset_mps=s * d[1],
        lift_coefficient_scale=1.0 + s * d[2])) for s in (1.0, -1.0))


def _kept_by_ground_flights(setup: FlightSetup, candidates: list[SweepCandidate], valid: list[SweepCandidate],
                            states: dict[float, LoopState], robust: bool) -> PreEntryPlan:
    """``robust`` False: the smallest valid bank whose closed-loop ground flight meets the spec (none: the least
    miss). ``robust``: of the banks whose ground flight meets the spec, the one whose worse corner flight misses
    least, the smallest within ``_CORNER_TIE_KM`` of it (module docstring); none meets the spec: the least miss."""
    corners = corner_setups(setup) if robust else ()
    flown: dict[float, SweepCandidate] = {}
    flights: dict[float, GroundFlight] = {}
    for c in sorted(valid, key=lambda c: c.bank_rad):
        flights[c.bank_rad] = flight = fly_and_report(setup, start=states[c.bank_rad])
        flown[c.bank_rad] = _flown(c, flight)
        if not flight.meets_spec:
            continue
        if not corners:
            break
        misses = [fly_and_report(k, c.bank_rad).terminal["errors"]["miss_distance_km"] for k in corners]
        flown[c.bank_rad] = replace(flown[c.bank_rad], corner_miss_m=1000.0 * max(misses))
    met = [c for c in flown.values() if c.flown_meets_spec]
    if not met:
        kept = min(flown.values(), key=lambda c: c.flown_miss_m).bank_rad
    elif not corners:
        kept = met[0].bank_rad
    else:
        least = min(c.corner_miss_m for c in met)
        kept = min(c.bank_rad for c in met if c.corner_miss_m <= least + 1000.0 * _CORNER_TIE_KM)
    return PreEntryPlan(kept, tuple(flown.get(c.bank_rad, c) for c in candidates), flight=flights[kept])


def _pulled_out(setup: FlightSetup, state: LoopState, bank_rad: float) -> bool:
    """Whether the vehicle climbs before the pre-entry dynamic pressure where pre-entry ended on the climb rule
    before that pressure. The spline profile hands over at -0.3 deg of flight-path angle, before the climb, so its
    gentlest banks no longer climb in pre-entry, though they pull out as high: such a bank's pre-entry is flown
    again with the climb rule at the pull-out (0 deg) to see whether it climbs. Without this the IXV's 10 deg was
    kept, a bank that climbs (the Shuttle-style sweep refuses it)."""
    if state.pending is None or state.pending[0].dynamic_pressure_pa >= \
            setup.nodes.guidance.pre_entry_end_dynamic_pressure_pa:
        return False
    at_pull_out = state.guidance.law.ending_pre_entry_at_pull_out(setup.nodes.guidance)
    again = fly_pre_entry(setup.with_parameters(guidance=at_pull_out), bank_rad)
    return any(p.flight_path_angle_rad > 0.0 for p in again.points)
