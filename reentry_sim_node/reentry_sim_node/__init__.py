"""Truth plant of the re-entry SIL: 3-DoF point-mass entry dynamics in ECI with RK4."""
