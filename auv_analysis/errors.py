"""Errors of the analysis tools: what a user can get wrong about a bag."""

from __future__ import annotations


class AnalysisError(Exception):
    """Base of every analysis error the CLI reports as one line."""
