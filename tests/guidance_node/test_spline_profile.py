"""guidance_node.spline_*: the spline reference profile of thesis ch. 4 against independent numbers.

Its splines against scipy's own not-a-knot splines of the node values; its range integral against
``scipy.integrate.quad`` of the same curve and against the range a closed-loop flight following
the profile actually covers; its derivatives against central finite differences; the corrected
profile against its limitations at every step of a flight; the five modes' node rules.
"""
import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.interpolate import CubicSpline

from guidance_node.entry_guidance import GuidanceTarget, build_guidance_model
from guidance_node.navigation_state import NavigationState
from guidance_node.parameters import GuidanceParameters
from guidance_node.spline_parameters import SPLINE_MODES
from guidance_node.spline_profile import initial_spline_profile
from guidance_node.spline_range import SplineBasis
from reentry_common.earth import STANDARD_GRAVITY_MPS2 as G0
from reentry_common.earth import great_circle_range_m
from reentry_common.vehicle import load_vehicle

TARGET = GuidanceTarget(math.radians(3.2721), math.radians(-123.1265), 26_000.0, 1.5)
EIP = (math.radians(-4.48), math.radians(173.48))
V_EIP = 7434.85


@pytest.fixture(scope="module")
def model():
    return build_guidance_model(load_vehicle(), *EIP, TARGET)


def law_for(model, mode="equidistant"):
    return initial_spline_profile(GuidanceParameters(profile="spline", spline_mode=mode), model, TARGET, V_EIP)


def test_phase_splines_are_scipy_not_a_knot_splines_of_the_nodes(model):
    """The basis form ``B(V) @ d`` equals scipy's not-a-knot spline of each phase's node values
    (straight line: nodes 4-10; connection: the cubic through 9-12 on [V10, V11]; heat-flux peak:
    11-14), and the straight-line spline's third derivative is continuous at its second and
    penultimate knots (the not-a-knot end condition)."""
    law = law_for(model)
    v, d = law.speeds, law.d
    for lo, hi, nodes in ((v[3], v[9], slice(3, 10)), (v[9], v[10], slice(8, 12)), (v[10], v[13], slice(10, 14))):
        ref = CubicSpline(v[nodes], d[nodes], bc_type="not-a-knot")
        x = np.linspace(lo, hi, 57)
        np.testing.assert_allclose(law.basis.rows(x) @ d, ref(x), rtol=1e-12, atol=1e-12)
    s = CubicSpline(v[3:10], d[3:10], bc_type="not-a-knot")
    for knot in (v[4], v[8]):
        assert s(knot - 1e-6, 3) == pytest.approx(s(knot + 1e-6, 3), rel=1e-6, abs=1e-12)
    np.testing.assert_allclose(law.basis.rows(v[3:]) @ d, d[3:], rtol=1e-12)  # through every node


def test_range_integral_equals_quadrature_of_the_profile(model):
    """``R(V)`` of the spline part (Gauss-Legendre on fixed points) against adaptive quadrature of
    ``V / D(V)`` (eq. 89) on an independent scipy spline of the nodes, plus the transition's closed form
    against quadrature of ``1 / D(E)`` over energy (eq. 90)."""
    law = law_for(model, "far_from_ceiling")
    v, d, t = law.speeds, law.d, law.terminal
    s = CubicSpline(v[3:10], d[3:10])
    c = CubicSpline(v[8:12], d[8:12])
    h = CubicSpline(v[10:14], d[10:14])
    for speed in (7000.0, 5411.0, 4000.0, 1500.0):
        pieces = [(v[3], min(speed, v[9]), s), (v[9], min(speed, v[10]), c), (v[10], min(speed, v[13]), h)]
        spline_part = sum(quad(lambda x, f=f: x / f(x), a, b, epsabs=1e-6, epsrel=1e-11)[0]
                          for a, b, f in pieces if b > a)
        e4, _ = law.e4(d[3])
        slope = (d[3] - t.drag_mps2) / (e4 - t.energy_jpkg)
        tr = quad(lambda e: 1.0 / (t.drag_mps2 + slope * (e - t.energy_jpkg)), t.energy_jpkg, e4,
                  epsrel=1e-12)[0]
        assert law._range(d, speed)[0] == pytest.approx(spline_part + tr, rel=1e-9)


def test_range_derivatives_equal_finite_differences(model):
    """``dR/dd_j`` for every node 4-14 (exact, eqs. 91-93 replaced by the integral of ``-V B_j / D^2``,
    with node 4 also moving the transition and E4) against central differences of the predicted range."""
    law = law_for(model)
    d = law.d.copy()
    for speed in (7300.0, 6000.0, 3000.0, 1200.0):
        _, _, grad = law._range(d, speed)
        for j in range(3, 14):
            e = np.zeros_like(d)
            e[j] = 1e-3
            fd = (law._range(d + e, speed)[0] - law._range(d - e, speed)[0]) / 2e-3
            assert grad[j] == pytest.approx(fd, rel=2e-4, abs=1e-3 * abs(grad).max()), (speed, j + 1)


@pytest.mark.parametrize("mode", SPLINE_MODES)
def test_mode_nodes_follow_the_thesis_rules_and_lie_within_the_limitations(model, mode):
    """Thesis 4.1: equidistant nodes are the corridor's middle (eq. 84); far-from-ceiling modes make a
    quasi-flat straight line (node 5 0.005 g below node 4, then 0.001 g per node); the shallow modes
    start 0.001 g above the terminal drag (never below 1.001 Df) and hold nodes 9-10 half-way between the
    ceiling and the corridor's middle; every node lies within the limitations."""
    law = law_for(model, mode)
    v, d, lim = law.speeds, law.d, law.limits
    assert np.all(d[3:] >= lim.lower_at(v[3:]) - 1e-9) and np.all(d[3:] <= lim.upper_at(v[3:]) + 1e-9)
    c = model.corridor
    mid = 0.5 * (np.interp(v, c.velocity_mps, c.upper_drag_mps2)
                 + np.interp(v, c.velocity_mps, c.ceiling_drag_mps2))
    inside = (mid[3:] > lim.lower_at(v[3:])) & (mid[3:] < lim.upper_at(v[3:]))
    if mode == "equidistant":
        np.testing.assert_allclose(d[3:][inside], mid[3:][inside], rtol=1e-12)
    elif mode in ("far_from_ceiling", "far_from_heat_flux"):
        free = (d[4:10] > lim.lower_at(v[4:10]) + 1e-9) & (d[4:10] < lim.upper_at(v[4:10]) - 1e-9)
        steps = np.diff(d[3:10])
        expected = -np.array([0.005] + [0.001] * 5) * G0
        np.testing.assert_allclose(steps[free & np.roll(free, 1)][1:], expected[free & np.roll(free, 1)][1:],
                                   rtol=1e-9)
    else:
        df = law.terminal.drag_mps2  # node 4 never below 1.001 Df (c > 0)
        assert d[3] == pytest.approx(max(df + 0.001 * G0, lim.lower_at(v[3]), 1.001 * df), rel=1e-9)
        # Nodes 9 and 10 half-way between the ceiling and the equidistant node (node 10: the project's reading,
        # the thesis leaves it open), so the straight line meets the connection without a dip to the ceiling.
        ceiling = np.interp(v[8:10], c.velocity_mps, c.ceiling_drag_mps2)
        np.testing.assert_allclose(d[8:10], 0.5 * (ceiling + mid[8:10]), rtol=1e-12)


def test_the_two_shallow_modes_are_one_profile(model):
    """Thesis L2108: "the reference profile is the same for the two cases" (far from the g-load limit, far from
    the dynamic-pressure limit), and their stringent upper limitations are both 0.15 g (L2196-L2203). Checked:
    the same nodes and the same limitations bit for bit, so one mode's sweeps and Monte Carlo hold for both."""
    q, n = law_for(model, "far_from_dynamic_pressure"), law_for(model, "far_from_load_factor")
    assert np.array_equal(q.speeds, n.speeds) and np.array_equal(q.d, n.d)
    assert np.array_equal(q.limits.lower_mps2, n.limits.lower_mps2)
    assert np.array_equal(q.limits.upper_mps2, n.limits.upper_mps2)


@pytest.fixture(scope="module")
def flight():
    """The IXV case flown closed loop with the spline profile (equidistant), pre-entry bank 16 deg."""
    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop
    from tests.conftest import REPO

    setup = FlightSetup.from_files(REPO / "scenarios" / "ixv_nominal.yaml",
                                   overrides={"guidance_node": {"profile": "spline"}})
    return fly_closed_loop(setup, pre_entry_bank_rad=math.radians(16.0))


def test_corrected_profile_never_leaves_its_limitations(flight):
    """At every closed-loop step before the transition, the corrected profile from V4 up to the current
    speed (the part still to be flown) lies within the lower and upper limitation (0.01 m/s^2)."""
    law = flight.guidance_object.law
    lim = law.limits
    checked = 0
    for out, pt in zip(flight.guidance, flight.points):
        if out.phase.value in ("pre_entry", "transition"):
            continue
        pr = out.profile
        v = np.array(pr.speeds_mps)
        d = np.nan_to_num(np.array(pr.drags_mps2))
        x = np.linspace(v[3], min(pt.speed_mps, v[13]), 200)
        ref = SplineBasis(v).rows(x) @ d
        assert np.all(ref >= lim.lower_at(x) - 1e-2) and np.all(ref <= lim.upper_at(x) + 1e-2), out.phase
        checked += 1
    assert checked > 500


def test_predicted_range_matches_the_range_a_flight_following_the_profile_covers(flight):
    """From the first straight-line step on, the vehicle follows the profile closely: the range the
    guidance predicts there equals the great-circle distance the flight then covers (the sum over its
    steps) within 2 % (the thesis' validation, 4.4: 0.92 %; the flat-flight range neglects cos(gamma)
    and g sin(gamma))."""
    i = next(k for k, o in enumerate(flight.guidance) if o.phase.value == "straight_line")
    pts = flight.points[i:]
    flown = sum(great_circle_range_m(a.latitude_rad, a.longitude_rad, b.latitude_rad, b.longitude_rad)
                for a, b in zip(pts, pts[1:]))
    assert flight.guidance[i].predicted_range_m == pytest.approx(flown, rel=0.02)


def test_spline_flight_passes_its_phases_in_order_and_meets_the_range(flight):
    """The spline phases follow each other (pre-entry, heat-flux peak, connection, straight line,
    transition) and the flight ends at the triggered Mach within 10 km of the target."""
    phases = [o.phase.value for o in flight.guidance]
    assert sorted(set(phases), key=phases.index) == ["pre_entry", "heat_flux_peak", "connection", "straight_line",
                                                      "transition"]
    last = flight.points[-1]
    assert flight.stop_reason == "mach_trigger"
    assert great_circle_range_m(last.latitude_rad, last.longitude_rad, TARGET.latitude_rad,
                                TARGET.longitude_rad) < 10_000.0


def test_basis_row_and_rows_agree_with_scipy_at_and_beyond_the_breaks(model):
    """The basis' own Horner evaluation (one speed and vectorised) against scipy's CubicSpline of the unit
    vectors, at the node speeds, between them and (extrapolation) slightly beyond the phase ends."""
    v = law_for(model).speeds
    basis = SplineBasis(v)
    eye = np.eye(14)
    for lo, hi, nodes in ((v[3], v[9], slice(3, 10)), (v[9], v[10], slice(8, 12)), (v[10], v[13], slice(10, 14))):
        ref = CubicSpline(v[nodes], eye[nodes], bc_type="not-a-knot")
        x = np.concatenate((v[nodes], np.linspace(lo + 0.5, hi - 0.5, 23)))
        np.testing.assert_allclose(basis.rows(x), ref(x), rtol=1e-11, atol=1e-12)
        for xi in x[(x > lo) & (x <= hi)]:
            np.testing.assert_allclose(basis.row(float(xi)), ref(xi), rtol=1e-11, atol=1e-12)


def test_not_a_knot_coefficients_are_scipys_bit_for_bit():
    """The spline coefficients the basis is built from (the unit vectors' splines) equal scipy's
    ``CubicSpline(x, np.eye(n), "not-a-knot").c`` exactly (not only closely: the golden bag regresses bit for
    bit), for 4 to 8 knots, spread and clustered."""
    from guidance_node.spline_range import unit_not_a_knot_coefficients

    rng = np.random.default_rng(12)
    for n in range(4, 9):
        for trial in range(60):
            x = np.sort(rng.uniform(300.0, 8000.0, n) if trial % 2 else 7000.0 + rng.uniform(0.0, 5.0, n))
            c = unit_not_a_knot_coefficients(x.tolist())
            assert c.flags.c_contiguous
            assert np.array_equal(c, CubicSpline(x, np.eye(n), bc_type="not-a-knot").c)


def test_kept_rows_after_moving_node_14_equal_rows_built_afresh(model):
    """At the handover only node 14 moves: the basis keeps its straight-line and connection splines, the
    quadrature and the limit samples keep their rows below V11; every number equals a basis, quadrature
    and law state built from scratch for the new speeds, and ``rows_ascending`` equals ``rows``. The
    build leaves the limit rows to the next pre-entry step; computed then, they equal a fresh basis'."""
    from guidance_node.spline_range import RangeQuadrature

    law = law_for(model)
    assert law.limit_v is None  # the build leaves the limit samples and rows to a pre-entry step
    law._fill_limit_rows()
    assert np.array_equal(law.limit_rows, SplineBasis(law.speeds).rows(law.limit_v))
    old_basis, old_quad = law.basis, law.quadrature
    law._start_at(7300.0, 1.4)
    assert law.basis.straight is old_basis.straight and law.quadrature is not old_quad
    fresh = SplineBasis(law.speeds)
    q = RangeQuadrature(fresh)
    assert np.array_equal(law.quadrature.rows, q.rows) and np.array_equal(law.quadrature.points, q.points)
    assert np.array_equal(q.rows.reshape(-1, 14), fresh.rows(q.points.ravel()))  # per interval = the masked path
    expected = fresh.rows(law.limit_v)
    above = law.limit_v > law.speeds[10]
    assert np.array_equal(law.limit_rows[~above], expected[~above])  # the heat-flux-peak rows wait for a bound
    from guidance_node.spline_profile import direction

    translation = direction({n: 1.0 for n in range(4, 11)})
    before = law._bounds(translation, 7300.0)  # moves none of nodes 11-14: the pending rows bound nothing
    law._bounds(direction({12: 1.0}), 7300.0)
    assert np.array_equal(law.limit_rows, expected)
    assert law._bounds(translation, 7300.0) == before
    v = law.speeds
    for lo, hi in ((v[3] - 50.0, v[3]), (v[3], v[4]), (v[8], v[9]), (v[9], v[10]), (v[10], v[12]), (v[3], v[13])):
        x = np.linspace(lo, hi, 9)
        assert np.array_equal(fresh.rows_ascending(x), fresh.rows(x))
    x = np.sort(np.concatenate((np.linspace(v[3] - 30.0, v[13], 601), v)))  # every node speed exactly, as the samples
    assert np.array_equal(fresh.rows_ascending(x), fresh.rows(x))


def test_bounds_of_a_kept_direction_equal_the_bounds_found_afresh_and_hold_the_limitations(model, monkeypatch):
    """The bounds of a phase's fixed direction from its kept samples (``keep=True``, the samples it moves found
    once) equal those found from every sample, at speeds across the profile, before and after the profile, the limit
    rows or the limitations change (the handover's node-14 move, a correction, a deep copy of the law, the upper
    limitation capped by a reachable drag); the samples kept through the node-14 move (the directions that move
    none of nodes 11-14) equal those found afresh; and the profile shifted to either bound stays within the
    limitations on every sample below the speed (1e-9 m/s^2)."""
    import copy

    from guidance_node import spline_profile
    from guidance_node.spline_profile import direction

    law = law_for(model)
    law._prepare_in_pre_entry()  # pre-entry's spare steps: the limit rows, then the straight line's samples
    assert law._limit_rows_done == law.limit_v.size and not law._seen
    law._prepare_in_pre_entry()
    dirs = [direction({n: 1.0 for n in range(4, 11)}), direction({11: 1.0}), direction({5: 1.0}),
            direction({4: 1.0, 5: 1.0, 6: 1.0, 7: 1.0, 8: 0.6, 9: 0.3}), direction({n: 1.0 for n in range(4, 15)})]
    assert list(law._seen) == [dirs[0].tobytes()]

    def check(law):
        v = law.speeds
        for speed in (v[13], 0.5 * (v[10] + v[13]), v[10] - 1.0, 0.5 * (v[5] + v[6]), v[3] + 5.0):
            for u in dirs:
                lo, hi = law._bounds(u, speed, keep=True)
                assert (lo, hi) == law._bounds(u, speed)
                below = law.limit_v <= speed
                for shift in (lo, hi):
                    if math.isfinite(shift):
                        drag = law.limit_rows[below] @ (law.d + shift * u)
                        assert np.all(drag >= np.minimum(law.limit_lower[below], law.limit_rows[below] @ law.d) - 1e-9)
                        assert np.all(drag <= np.maximum(law.limit_upper[below], law.limit_rows[below] @ law.d) + 1e-9)

    def kept_equal_fresh(law):
        for key, kept in law._seen.items():
            u = np.frombuffer(key)
            law._fill_limit_rows(u)
            fresh = law._samples_seen_by(u)
            assert kept.index == fresh.index and all(np.array_equal(a, b) for a, b in zip(kept[1:], fresh[1:]))

    check(law)
    law._start_at(7300.0, 1.4)  # the heat-flux-peak rows change: filled by the first bound of a u that needs them
    assert list(law._seen) == [dirs[0].tobytes(), dirs[2].tobytes(), dirs[3].tobytes()]  # those below V11 kept
    kept_equal_fresh(law)
    check(law)
    kept_equal_fresh(law)
    law.d = law.d + 0.3 * dirs[0]
    check(law)
    check(copy.deepcopy(law))
    upper = law.limit_upper.copy()
    curve = np.linspace(law.speeds[13], law.speeds[9], 50)  # a reachable drag 20 % under the upper limitation
    monkeypatch.setattr(spline_profile, "reachable_drag", lambda *a: (curve, 0.8 * law.limits.upper_at(curve)))
    law._cap_at_reachable_drag(NavigationState(0.0, 0.0, 0.0, 65_000.0, 7300.0, -0.02, 1.5, 1.4, 480.0))
    assert np.any(law.limit_upper < upper)  # the cap lowered the upper limitation: new bounds
    check(law)


@pytest.mark.parametrize("mode, range_to_go_km, heat_flux_peak_only, straight_line_moved", [
    ("far_from_ceiling", 3600.0, True, True),  # high profile, far target: nodes 11-13 down
    ("far_from_dynamic_pressure", 2300.0, True, False),  # near target: nodes 11-13 up, enough on their own
    ("far_from_dynamic_pressure", 2150.0, True, True),  # nearer: nodes 11-13 up as far as they go, then 4-10
    ("far_from_dynamic_pressure", 4500.0, False, True),  # nodes 4-5 on the lower limitation: nodes 4-13 down
])
def test_handover_translation_reaches_the_range_to_go_past_the_straight_line_limits(model, mode, range_to_go_km,
                                                                                    heat_flux_peak_only,
                                                                                    straight_line_moved):
    """Thesis 4.5 stage 1 moves the straight-line nodes 4-10 rigidly; where they reach a limitation first, the
    heat-flux-peak nodes 11-13 follow, each the same fraction of its distance to the limitation on that side,
    then (if a limitation still stops them) nodes 4-13. For less range the heat-flux-peak nodes go first, and the
    straight line moves only for what they cannot remove (its upper limitation is the drag kept in reserve for
    the flight's reversals). Checked: the predicted range equals the range to go (Newton's 50 m); for more range
    the straight line touches its limitation; for less it is shifted rigidly, and only when nodes 11-13 stopped
    short; nodes 11-13 moved by one common fraction when they alone moved toward the limitation; the profile
    does not leave its limitations (where a mode's splines overshoot them between nodes, it goes no farther
    out)."""
    from guidance_node.drag_model import specific_energy_jpkg
    from guidance_node.navigation_state import NavigationState
    from reentry_common.topics import GuidancePhase as Phase

    # the reachable-drag cap off (as shipped): this hand-over state is made up, and from -0.5 deg even 90 deg of bank
    # builds the drag too slowly for the near target (tests/guidance_node/test_reachable_drag.py)
    law = initial_spline_profile(GuidanceParameters(profile="spline", spline_mode=mode, spline_reachable_bank_deg=0.0),
                                 model, TARGET, V_EIP)
    nav = NavigationState(270.0, 0.0, 0.0, 79_800.0, 7425.0, math.radians(-0.5), 0.0, 1.48, 480.0)
    energy = specific_energy_jpkg(nav.speed_mps, nav.altitude_m)
    law.prepare(Phase.PRE_ENTRY, Phase.HEAT_FLUX_PEAK, nav, energy)
    before = law.d.copy()
    farther = range_to_go_km * 1000.0 > law.predict_range(nav.speed_mps, energy)
    while law._translate_stage(nav.speed_mps, range_to_go_km * 1000.0):  # the handover translation's steps
        pass
    assert law.predict_range(nav.speed_mps, energy) == pytest.approx(range_to_go_km * 1000.0, abs=50.0)
    v = law.speeds
    x = np.linspace(v[3], v[9], 400)
    straight = law.basis.rows(x) @ law.d
    side = law.limits.lower_at(x) if farther else law.limits.upper_at(x)
    shift = law.d[3:10] - before[3:10]
    if farther:
        assert np.min(np.abs(straight - side)) < 1e-3
    elif straight_line_moved:
        assert shift[0] > 0.0 and np.ptp(shift) < 1e-9  # rigid
    else:
        assert not shift.any()
    if heat_flux_peak_only:
        limit = law.limits.lower_at(v[10:13]) if farther else law.limits.upper_at(v[10:13])
        fraction = (law.d[10:13] - before[10:13]) / (limit - before[10:13])
        assert 0.0 < fraction[0] <= 1.0
        np.testing.assert_allclose(fraction, fraction[0], rtol=1e-9)
    x = np.linspace(v[3], v[13], 800)
    lo, hi = law.limits.lower_at(x), law.limits.upper_at(x)
    old, new = law.basis.rows(x) @ before, law.basis.rows(x) @ law.d  # the mode's own overshoot may lie outside
    tol = 1e-3  # the limitations are enforced on the corridor's speed grid (10 m/s), the spline bends between
    assert np.all(new >= np.minimum(lo, old) - tol) and np.all(new <= np.maximum(hi, old) + tol)


def test_the_handover_translation_takes_one_newton_search_per_step_after_the_handovers_own(monkeypatch):
    """Issue 12's step time: the handover's step moves node 14 to the vehicle's point and no more, so its reference
    is the sensed drag there whatever the translation does; the translation follows, one Newton search per step
    (at most five: for less range, the straight line's shift, three onto a limitation), each from its own step's
    state; the last search ends on the range to go (Newton's 50 m), and from then on the steps correct. Counted
    in the IXV flight (equidistant) by wrapping the law's Newton search and the guidance step."""
    from guidance_node import spline_profile
    from guidance_node.entry_guidance import EntryGuidance
    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop
    from tests.conftest import REPO

    steps, searches = [], []
    update, newton = EntryGuidance.update, spline_profile.SplineProfileLaw._newton_along

    def counted_update(self, nav):
        steps.append(nav)
        return update(self, nav)

    def counted_newton(self, u, speed, range_to_go, part, keep=False):
        r = newton(self, u, speed, range_to_go, part, keep)
        searches.append((len(steps) - 1, r, range_to_go))
        return r

    monkeypatch.setattr(EntryGuidance, "update", counted_update)
    monkeypatch.setattr(spline_profile.SplineProfileLaw, "_newton_along", counted_newton)
    setup = FlightSetup.from_files(REPO / "scenarios" / "ixv_nominal.yaml",
                                   overrides={"guidance_node": {"profile": "spline"}})
    result = fly_closed_loop(setup, pre_entry_bank_rad=math.radians(16.0))
    h = next(i for i, o in enumerate(result.guidance) if o.phase.value != "pre_entry")
    assert result.guidance[h].drag_reference_mps2 == pytest.approx(steps[h].drag_mps2, rel=1e-9)
    per_step = [i for i, _, _ in searches]
    assert per_step == list(range(h + 1, h + 1 + len(per_step)))  # one per step, from the step after the handover
    assert 2 <= len(per_step) <= 5
    _, r, range_to_go = searches[-1]
    assert r == pytest.approx(range_to_go, abs=50.0)


def test_a_handover_below_node_13_translates_in_its_own_step(model):
    """Where the vehicle hands over below node 13 (a late, steep pre-entry), node 14 goes 1 m/s above node 13 instead
    of to the vehicle's point, so the handover's reference lies on the part the translation moves: that step runs
    every search at once. Checked: after the handover step's one correction no search is left and the profile
    predicts the range to go (Newton's 50 m), asked 50 km beyond its own prediction."""
    from guidance_node.drag_model import specific_energy_jpkg
    from reentry_common.topics import GuidancePhase as Phase

    law = law_for(model)
    nav = NavigationState(400.0, 0.0, 0.0, 66_000.0, 6500.0, math.radians(-0.5), 0.0, 10.0, 9000.0)
    assert nav.speed_mps < law.speeds[12]
    energy = specific_energy_jpkg(nav.speed_mps, nav.altitude_m)
    law.prepare(Phase.PRE_ENTRY, Phase.STRAIGHT_LINE, nav, energy)
    aim = law.predict_range(nav.speed_mps, energy) + 50_000.0
    law.correct(Phase.STRAIGHT_LINE, nav.speed_mps, energy, aim)
    assert law._translation is None
    assert law.predict_range(nav.speed_mps, energy) == pytest.approx(aim, abs=50.0)


def test_the_builds_quadrature_follows_in_the_next_pre_entry_step_with_the_same_numbers(model):
    """Issue 12's step time: the build's step (the first) leaves the range quadrature to the next pre-entry step,
    so it predicts no range (NaN); from that step on the law predicts, bit for bit, what a law built with its
    quadrature at once (the ground tools' ``initial_spline_profile``) predicts."""
    from guidance_node.drag_model import specific_energy_jpkg
    from guidance_node.spline_profile import SplineProfileLaw
    from reentry_common.topics import GuidancePhase as Phase

    params = GuidanceParameters(profile="spline")
    law = SplineProfileLaw(params, model, TARGET)
    first = NavigationState(0.0, 0.0, 0.0, 120e3, V_EIP, math.radians(-1.2), 0.0, 0.0, 0.1)
    energy = specific_energy_jpkg(V_EIP, 120e3)
    law.build(first)
    law.prepare(Phase.PRE_ENTRY, Phase.PRE_ENTRY, first, energy)  # the build's step
    assert math.isnan(law.predict_range(V_EIP, energy))
    law.prepare(Phase.PRE_ENTRY, Phase.PRE_ENTRY, first._replace(time_s=1.0), energy)  # the next step
    at_once = initial_spline_profile(params, model, TARGET, V_EIP)
    for speed in (V_EIP, 7300.0, 6000.0, 4000.0):
        e = specific_energy_jpkg(speed, 60e3)
        assert law.predict_range(speed, e) == at_once.predict_range(speed, e)


def test_toward_the_lower_limitation_the_straight_line_goes_onto_it_before_the_heat_flux_peak_nodes(model):
    """The equidistant straight line has the corridor middle's shape (node 7 about 1 m/s^2 above nodes 4 and 10);
    shifted rigidly down, its first node on the lower limitation stops it with the others above: a hump over
    the ceiling at low speed, which the vehicle overshoots (sweep case 103 of seed 61 missed by 10.8 km). For
    more range the translation then moves nodes 4-10 onto the limitation (each in proportion to its distance)
    before the heat-flux-peak nodes, as far as the spline between them stays above it: checked that the hump is
    gone (the nodes' heights above the limitation differ by less than 0.15 m/s^2, from more than 0.5), the
    straight line touches the limitation, nodes 11-13 moved by one fraction of their distance, and the
    predicted range is the range to go."""
    from guidance_node.drag_model import specific_energy_jpkg
    from guidance_node.navigation_state import NavigationState
    from reentry_common.topics import GuidancePhase as Phase

    law = law_for(model, "equidistant")
    nav = NavigationState(270.0, 0.0, 0.0, 79_800.0, 7425.0, math.radians(-0.5), 0.0, 1.48, 480.0)
    energy = specific_energy_jpkg(nav.speed_mps, nav.altitude_m)
    law.prepare(Phase.PRE_ENTRY, Phase.HEAT_FLUX_PEAK, nav, energy)
    before = law.d.copy()
    lower = law.limits.lower_at(law.speeds)
    assert np.ptp(before[3:10] - lower[3:10]) > 0.5  # the mode's straight line is not parallel to its limitation
    while law._translate_stage(nav.speed_mps, 4_700_000.0):  # the handover translation's steps
        pass
    assert law.predict_range(nav.speed_mps, energy) == pytest.approx(4_700_000.0, abs=50.0)
    assert np.ptp(law.d[3:10] - lower[3:10]) < 0.15
    x = np.linspace(law.speeds[3], law.speeds[9], 400)
    assert np.min(np.abs(law.basis.rows(x) @ law.d - law.limits.lower_at(x))) < 1e-3
    fraction = (law.d[10:13] - before[10:13]) / (lower[10:13] - before[10:13])
    assert 0.0 < fraction[0] < 1.0
    np.testing.assert_allclose(fraction, fraction[0], rtol=1e-9)


def test_a_blocked_rigid_group_moves_its_free_nodes_toward_the_limitation(model):
    """The shallow mode rests nodes 4 and 5 on the lower limitation, so the heat-flux-peak phase's rigid shift
    of nodes 4-10 cannot go down. Asked for 100 km more range, the step passes to the nodes whose lowering adds
    range: those on the limitation stay, the others (node 9 too, although with not-a-knot splines lowering it
    alone bends the connection up: here dR/dd9 > 0) move by one fraction of their distance to the limitation,
    none by more than the phase's step limit, and the predicted range grows. (Until the ninth session node 9
    was left out: see the next test.)"""
    from guidance_node.drag_model import specific_energy_jpkg
    from guidance_node.navigation_state import NavigationState
    from reentry_common.topics import GuidancePhase as Phase

    law = law_for(model, "far_from_dynamic_pressure")
    nav = NavigationState(270.0, 0.0, 0.0, 79_800.0, 7425.0, math.radians(-0.5), 0.0, 1.48, 480.0)
    energy = specific_energy_jpkg(nav.speed_mps, nav.altitude_m)
    law.prepare(Phase.PRE_ENTRY, Phase.HEAT_FLUX_PEAK, nav, energy)
    law._translation = None  # past the handover translation: the per-step correction
    before, r0 = law.d.copy(), law.predict_range(nav.speed_mps, energy)
    lower = law.limits.lower_at(law.speeds)
    assert before[3] == pytest.approx(lower[3]) and before[4] == pytest.approx(lower[4])
    law.correct(Phase.HEAT_FLUX_PEAK, nav.speed_mps, energy, r0 + 100_000.0)
    moved = law.d[3:10] - before[3:10]
    assert moved[0] == 0.0 and moved[1] == 0.0  # nodes 4 and 5 stay on the limitation
    assert law._range(law.d, nav.speed_mps)[2][8] > 0.0  # dR/dd9 > 0: node 9 alone acts against the others
    down = moved < 0.0
    assert down[5] and down.sum() >= 3  # node 9 comes down with them
    fraction = moved[down] / (lower[3:10][down] - before[3:10][down])
    np.testing.assert_allclose(fraction, fraction[0], rtol=1e-9)
    assert np.max(-moved) <= GuidanceParameters().spline_heat_flux_peak_step_max_mps2 + 1e-12
    assert law.predict_range(nav.speed_mps, energy) > r0


def test_heat_flux_peak_correction_keeps_the_drag_rising_as_the_speed_falls(model):
    """A vehicle that lofts after the handover flies long while its bank saturates; in the seed-2026 Monte Carlo
    (far_from_heat_flux) the correction then raised node 12 some 4 m/s^2 above node 11, and each such flight
    overshot the hump and skipped in the connection (11 of 1000 out of spec). After the handover translation,
    asked at every step for 12 km less range than predicted while the speed falls from 7350 to 6850 m/s (as such
    a flight did), the corrected nodes 11-14 must stay in order (node k >= node k + 1: the drag never falls as
    the speed falls), the bound must be reached (nodes 11 and 12 equal: the test exercises it) and the drag
    must still go up (less range)."""
    from guidance_node.drag_model import specific_energy_jpkg
    from guidance_node.navigation_state import NavigationState
    from reentry_common.topics import GuidancePhase as Phase

    law = law_for(model, "far_from_heat_flux")
    nav = NavigationState(340.0, 0.0, 0.0, 80_300.0, 7360.0, math.radians(-0.3), 0.0, 1.45, 480.0)
    energy = specific_energy_jpkg(nav.speed_mps, nav.altitude_m)
    law.prepare(Phase.PRE_ENTRY, Phase.HEAT_FLUX_PEAK, nav, energy)
    while law._translate_stage(nav.speed_mps, 4_620_000.0):  # the handover translation's steps
        pass
    start = law.d.copy()
    reached = 0
    for speed in np.linspace(7350.0, 6850.0, 300):
        law.correct(Phase.HEAT_FLUX_PEAK, speed, energy, law.predict_range(speed, energy) - 12_000.0)
        assert np.all(np.diff(law.d[10:14]) <= 1e-12), law.d[10:14]
        reached += law.d[11] == pytest.approx(law.d[10], abs=1e-9)
    assert reached > 50
    assert np.all(law.d[3:13] > start[3:13])


def test_cycles_of_more_and_less_range_do_not_build_a_hump_at_node_9(model):
    """The shallow modes' nodes 4 and 5 rest on the lower limitation, so for more range the rigid shift of nodes
    4-10 is blocked and its step passes to the free nodes (previous test). If node 9 were left out there (its
    move alone acts against the range), each cycle of less range (the rigid shift up) and more range (the
    others down) would leave it higher: sweep case 93 of seed 61 (shallow, 40 % of its band) reached the
    straight line with node 9 2.5 m/s^2 above nodes 8 and 10, overshot it at 0 deg of bank and ended 16 km
    short. Six cycles of 20 steps asking for 100 km less, then 100 km more range at 7300 m/s: node 9's height
    above the mean of nodes 8 and 10 must not grow (it is 0.24 m/s^2 at the start; 1.87 with node 9 left out)."""
    from guidance_node.drag_model import specific_energy_jpkg
    from guidance_node.navigation_state import NavigationState
    from reentry_common.topics import GuidancePhase as Phase

    law = law_for(model, "far_from_dynamic_pressure")
    nav = NavigationState(270.0, 0.0, 0.0, 79_800.0, 7425.0, math.radians(-0.5), 0.0, 1.48, 480.0)
    energy = specific_energy_jpkg(nav.speed_mps, nav.altitude_m)
    law.prepare(Phase.PRE_ENTRY, Phase.HEAT_FLUX_PEAK, nav, energy)
    law._translation = None  # past the handover translation: the per-step correction
    speed = 7300.0

    def hump(d):
        return d[8] - 0.5 * (d[7] + d[9])

    start = hump(law.d)
    for _ in range(6):
        for sign in (-1.0, 1.0):
            for _ in range(20):
                law.correct(Phase.HEAT_FLUX_PEAK, speed, energy,
                            law.predict_range(speed, energy) + sign * 100_000.0)
        assert hump(law.d) <= start + 1e-3


def test_heat_flux_end_speed_is_the_highest_grid_speed_below_entry_where_heat_flux_no_longer_bounds(model):
    """V11 from the precomputed candidates equals a plain scan of the corridor grid (the highest speed below the
    entry speed where the heat-flux drag is at or above the pressure-load drag), for entry speeds across and
    beyond the grid, and falls back to 3/4 of the entry speed below every candidate."""
    from guidance_node.spline_geometry import heat_flux_end_candidates, heat_flux_end_speed

    c = model.corridor
    candidates = heat_flux_end_candidates(c)
    grid = c.velocity_mps.tolist()
    for entry in [grid[0] - 1.0, *grid[::37], grid[-1], grid[-1] + 500.0, 7434.85]:
        rows = zip(grid, c.heat_flux_drag_mps2, c.pressure_load_drag_mps2)
        scan = [v for v, hf, pl in rows if hf >= pl and v < entry]
        expected = max(scan) if scan else 0.75 * entry
        assert heat_flux_end_speed(c, entry, candidates) == expected == heat_flux_end_speed(c, entry)


def test_node_four_energy_interpolates_as_numpy_bit_for_bit(model):
    """E4(D4)'s altitude from the drag table, on Python floats, equals ``np.interp`` of the same table exactly:
    at random log-drags inside and outside the table and at its own points."""
    law = law_for(model)
    table = law.e4
    xs, hs = np.array(table._x), np.array(table._h)
    rng = np.random.default_rng(3)
    for x in [*rng.uniform(xs[0] - 1.0, xs[-1] + 1.0, 5000), *xs[::7], xs[0], xs[-1]]:
        assert table._altitude(float(x)) == float(np.interp(float(x), xs, hs))


def test_prebuilt_straight_line_spline_is_used_only_on_its_own_speeds(model):
    """The law's basis takes the straight-line splines made before flight (the same object) when the node 4-10
    speeds are theirs, and its rows equal a basis built afresh; a prebuilt spline of other speeds is not used."""
    from guidance_node.spline_range import straight_line_spline

    law = law_for(model)
    assert law.basis.straight is law._pre.straight
    v = law.speeds
    x = np.linspace(v[3], v[13], 301)
    assert np.array_equal(law.basis.rows(x), SplineBasis(v).rows(x))
    other = straight_line_spline(v[3:10] + 1.0)
    assert SplineBasis(v, straight=other).straight is not other


@pytest.mark.parametrize("mode", SPLINE_MODES)
def test_the_builds_limitations_from_before_flight_equal_those_made_for_its_nodes(model, mode):
    """The limitations the build takes ready-made (the usual V11, no margin capped: made before the first step)
    equal exactly ``limitations()`` of the built node speeds, in every mode; with a limit distance small enough to cap
    the margins the build makes them for its nodes instead, and they are those of the capped margins."""
    from dataclasses import replace

    from guidance_node.spline_geometry import limitations

    law = law_for(model, mode)
    assert law.limits is law._uncapped[1]
    fresh = limitations(mode, model.corridor, law.speeds, law.params)
    assert np.array_equal(law.limits.lower_mps2, fresh.lower_mps2)
    assert np.array_equal(law.limits.upper_mps2, fresh.upper_mps2)
    tight = replace(law.params, spline_limit_distance_fraction=0.01)
    capped = initial_spline_profile(tight, model, TARGET, V_EIP)
    assert capped.limits is not capped._uncapped[1]
    fresh = limitations(mode, model.corridor, capped.speeds, tight)
    assert np.array_equal(capped.limits.lower_mps2, fresh.lower_mps2)
    assert not np.array_equal(capped.limits.lower_mps2, law.limits.lower_mps2)  # the cap binds: other limitations


def test_bounds_of_a_one_off_direction_equal_the_definition_on_every_sample(model):
    """The bounds of a direction used once (the translation's, a move toward a limitation), found on the samples of
    the phase splines through its nodes only, equal the definition evaluated on every limit sample below the
    speed: the largest shifts within both limitations (a sample already outside may only come back), for
    directions on the straight line, the connection, the heat-flux peak and across them, at speeds in each phase."""
    from guidance_node.spline_profile import direction

    law = law_for(model)
    law._start_at(7300.0, 1.4)
    rng = np.random.default_rng(5)
    v = law.speeds
    for nodes in ((4, 5), (7, 8), (9, 10), (10,), (11,), (11, 12), (13, 14), (12, 13), range(4, 11), range(4, 15),
                  (8, 13), (5, 11)):
        u = direction({n: float(rng.uniform(0.2, 2.0)) * rng.choice((-1.0, 1.0)) for n in nodes})
        law._fill_limit_rows(u)
        for speed in (v[13], 0.5 * (v[10] + v[11]), 0.5 * (v[9] + v[10]), 0.5 * (v[5] + v[6])):
            below = law.limit_v <= speed
            dd, b = law.limit_rows[below] @ law.d, law.limit_rows[below] @ u
            lo_lim, hi_lim = law.limit_lower[below], law.limit_upper[below]
            d_min, d_max = -math.inf, math.inf
            for k in np.flatnonzero(np.abs(b) > 1e-9):
                to_lower, to_upper = min(lo_lim[k] - dd[k], 0.0) / b[k], max(hi_lim[k] - dd[k], 0.0) / b[k]
                d_min, d_max = max(d_min, min(to_lower, to_upper)), min(d_max, max(to_lower, to_upper))
            assert law._bounds(u, speed) == law._ordered_bounds(u, d_min, d_max)
    assert law._bounds(np.zeros(14), v[13]) == law._ordered_bounds(np.zeros(14), -math.inf, math.inf)
