"""Errors of the run tools."""

from __future__ import annotations


class LaunchError(Exception):
    """A run cannot start (its bag target is taken) or a node failed to start or died."""
