"""Entry guidance of the re-entry SIL: drag-velocity reference profile, range prediction and correction, lateral reversals."""
