"""reentry_sil: the command line and tooling around the re-entry GNC software-in-the-loop."""
