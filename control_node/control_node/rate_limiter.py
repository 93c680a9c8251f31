"""Bank-angle rate limiter (thesis L280-L282, 12 deg/s at L681-L682).

The limiter acts on the signed bank angle, so a bank reversal from +sigma to -sigma passes
through wings level and takes ``2 |sigma| / rate`` seconds (design note 1.3 item 3)::

    sigma_k = sigma_{k-1} + clip(sigma_cmd - sigma_{k-1}, -rate dt, +rate dt)
"""
from __future__ import annotations

import math

__all__ = ["BankRateLimiter"]


class BankRateLimiter:
    """Signed-bank rate limiter; ``bank_rad`` is the last output."""

    def __init__(self, rate_limit_rps: float, initial_bank_rad: float = 0.0):
        if not (rate_limit_rps > 0.0 and math.isfinite(rate_limit_rps)):
            raise ValueError(f"rate_limit_rps must be a positive number, got {rate_limit_rps}")
        self.rate_limit_rps = float(rate_limit_rps)
        self.bank_rad = float(initial_bank_rad)

    def update(self, command_rad: float, dt: float) -> float:
        max_step = self.rate_limit_rps * dt
        step = min(max_step, max(-max_step, command_rad - self.bank_rad))
        self.bank_rad += step
        return self.bank_rad
