"""Errors of the auv_gnc tooling: one class per kind of failure a user can cause."""

from __future__ import annotations


class AuvSimError(Exception):
    """Base of every error the CLI reports as one line."""


class ConfigError(AuvSimError):
    """A scenario, vehicle or sea file is invalid; the message names the field and range."""


class LaunchError(AuvSimError):
    """A node failed to start or died during a run."""
