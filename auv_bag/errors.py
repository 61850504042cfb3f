"""Errors of bag I/O."""

from __future__ import annotations


class BagError(Exception):
    """A bag cannot be created or written."""


class BagReadError(Exception):
    """A bag is missing, not a bag, or unreadable from its start."""
