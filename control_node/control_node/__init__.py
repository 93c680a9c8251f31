"""Entry control of the re-entry SIL: PID on drag acceleration with bank rate limiter."""
