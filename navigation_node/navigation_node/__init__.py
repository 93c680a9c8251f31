"""Navigation of the re-entry SIL: pass-through of the plant state (room for sensor models)."""
