"""Errors of the configuration layer."""

from __future__ import annotations


class ConfigError(Exception):
    """A scenario, vehicle or sea is invalid; the message names the field and the allowed range."""
