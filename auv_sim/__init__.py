"""Tooling of auv_gnc: scenarios, launcher, recorder, headless runner and analysis."""
