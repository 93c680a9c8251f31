"""The one check of a flight's peaks against the corridor limits, shared by the report (``limits_exceeded``,
``meets_spec``) and the ground planning (refusals, band edges: ``describe_limits_exceeded``)."""
import math

from reentry_common.vehicle import CorridorLimits
from reentry_sil.reports.report import corridor_peaks, describe_limits_exceeded, limits_exceeded


class _Point:
    def __init__(self, q_wpm2, p_pa, n_g):
        self.heat_flux_wpm2, self.dynamic_pressure_pa, self.load_factor_g = q_wpm2, p_pa, n_g


def test_peaks_are_the_largest_values_of_the_flight():
    pts = [_Point(1.0e5, 3000.0, 1.5), _Point(7.0e5, 2500.0, 2.0), _Point(2.0e5, 9000.0, 1.0)]
    assert corridor_peaks(pts) == {"heat_flux_wpm2": 7.0e5, "dynamic_pressure_pa": 9000.0, "load_factor_g": 2.0}


def test_a_peak_exceeds_only_a_finite_limit_strictly_below_it():
    peaks = {"heat_flux_wpm2": 6.5e5, "dynamic_pressure_pa": 9000.0, "load_factor_g": 3.0, "bank_rate_deg_s": 12.0}
    limits = {"heat_flux_wpm2": 6.0e5, "dynamic_pressure_pa": None, "load_factor_g": 3.0, "bank_rate_deg_s": 12.0}
    assert limits_exceeded(peaks, limits) == ["heat_flux_wpm2"]  # at the limit is within it; None: no limit
    assert limits_exceeded({**peaks, "bank_rate_deg_s": 12.0 + 1e-10}, limits) == ["heat_flux_wpm2"]  # rounding
    assert limits_exceeded({**peaks, "bank_rate_deg_s": 12.001}, limits) == ["heat_flux_wpm2", "bank_rate_deg_s"]


def test_the_phrases_name_each_exceeded_corridor_limit_with_both_numbers():
    limits = CorridorLimits(heat_flux_wpm2=6.0e5, dynamic_pressure_pa=math.inf, load_factor_g=2.5)
    peaks = {"heat_flux_wpm2": 6.5e5, "dynamic_pressure_pa": 1e9, "load_factor_g": 2.6, "bank_rate_deg_s": 99.0}
    assert describe_limits_exceeded(peaks, limits) == [
        "the heat-flux limit (650 kW/m^2 against 600)", "the load-factor limit (2.6 g against 2.5)"]
    assert describe_limits_exceeded({**peaks, "heat_flux_wpm2": 6.0e5, "load_factor_g": 2.5}, limits) == []
