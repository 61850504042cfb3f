"""Errors of a campaign: a bad spec is a ConfigError (one line naming the field, as a scenario's);
a results directory that cannot take this campaign is a CampaignError."""

from __future__ import annotations

from auv_config.errors import ConfigError


class SpecError(ConfigError):
    """A campaign spec that fails validation."""


class CampaignError(Exception):
    """A campaign that cannot start or report (its results directory, its results file)."""


class StoreFull(CampaignError):
    """The disk under a campaign's results is full: the campaign stops with the rows it wrote."""
