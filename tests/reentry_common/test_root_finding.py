"""bracketed_root against closed-form roots and scipy.optimize.brentq (the same method, independently coded)."""
import math

import pytest
from scipy.optimize import brentq

from reentry_common.root_finding import bracketed_root

# (f, a, b, closed-form root or None)
CASES = [
    (lambda x: x * x - 2.0, 0.0, 2.0, math.sqrt(2.0)),
    (lambda x: math.cos(x) - x, 0.0, 1.0, None),  # the Dottie number, 0.7390851332151607
    (lambda x: x ** 3 - 2.0 * x - 5.0, 2.0, 3.0, None),  # Wallis' cubic, 2.0945514815423265
    (lambda x: math.exp(x) - 10.0, 0.0, 5.0, math.log(10.0)),
    (lambda x: math.log(x) - 1.0, 1.0, 10.0, math.e),
    (lambda x: math.tanh(50.0 * (x - 0.3)), -1.0, 1.0, 0.3),  # steep: bisection must carry it
    (lambda x: math.atan(x - 1e3), 0.0, 1e6, 1e3),  # wide bracket
]


@pytest.mark.parametrize("f, a, b, root", CASES)
def test_matches_closed_form_and_brentq(f, a, b, root):
    """The root is within xtol + rtol|x| of the closed form (where one exists) and of brentq's."""
    xtol, rtol = 1e-12, 1e-12
    x = bracketed_root(f, a, b, xtol=xtol, rtol=rtol)
    ref = brentq(f, a, b, xtol=xtol, rtol=rtol)
    tol = 2.0 * (xtol + rtol * abs(ref))
    assert abs(x - ref) <= tol
    if root is not None:
        assert abs(x - root) <= tol
    assert a <= x <= b


def test_triple_root_like_brentq():
    """A triple root (flat: interpolation crawls, Brent falls back to bisection) is found to 1e-6
    within the iteration limit, where brentq finds it too."""
    f = lambda x: (x - 1.0) ** 3  # noqa: E731
    x = bracketed_root(f, 0.0, 3.0, xtol=1e-6)
    assert abs(x - 1.0) <= 1e-6
    assert abs(x - brentq(f, 0.0, 3.0, xtol=1e-6)) <= 1e-6


def test_known_constants():
    """Dottie number and Wallis' root, to 1e-15 (values from the literature, not from scipy)."""
    assert bracketed_root(lambda x: math.cos(x) - x, 0.0, 1.0, xtol=1e-16) == pytest.approx(0.7390851332151607,
                                                                                          abs=2e-15)
    assert bracketed_root(lambda x: x ** 3 - 2 * x - 5, 2.0, 3.0, xtol=1e-16) == pytest.approx(2.0945514815423265,
                                                                                             abs=2e-15)


def test_bracket_order_and_exact_ends():
    """The bracket may be given in either order; a root at an end is returned as is."""
    f = lambda x: x - 0.25  # noqa: E731
    assert bracketed_root(f, 1.0, 0.0) == pytest.approx(0.25, abs=1e-12)
    assert bracketed_root(f, 0.25, 1.0) == 0.25
    assert bracketed_root(f, 0.0, 0.25) == 0.25


def test_coarse_tolerance_is_honoured_and_cheap():
    """With xtol = 0.01 (the guidance's altitude search) the answer is within 0.01 and takes few
    evaluations; the method never needs more evaluations than bisection would."""
    calls = []

    def f(h):
        calls.append(h)
        return math.log(math.exp(-h / 7000.0)) - math.log(math.exp(-52_345.6 / 7000.0))

    h = bracketed_root(f, 0.0, 150_000.0, xtol=0.01)
    assert abs(h - 52_345.6) <= 0.01
    bisection_evaluations = math.ceil(math.log2(150_000.0 / 0.01)) + 2
    assert len(calls) <= bisection_evaluations


def test_same_sign_is_an_error():
    """No sign change: a ValueError that says so, instead of a wrong answer."""
    with pytest.raises(ValueError, match="opposite signs"):
        bracketed_root(lambda x: x * x + 1.0, -1.0, 1.0)


def test_non_finite_is_an_error():
    """A NaN inside the bracket stops the search with a ValueError."""
    with pytest.raises(ValueError, match="not finite"):
        bracketed_root(lambda x: math.nan if 0.4 < x < 0.6 else x - 0.5, 0.0, 1.0)
