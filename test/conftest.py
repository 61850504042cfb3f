"""Shared fixtures: every test that touches ROS gets a leased domain of its own (``auv_ros.domains``:
never one another run on this host holds) and localhost discovery. A ``ROS_DOMAIN_ID`` of the
shell is dropped: a run asked for one domain would refuse to share it with the next test's run."""

from __future__ import annotations

import os
from pathlib import Path

import portable_arithmetic  # noqa: F401  (first: before numpy loads)
import pytest
import yaml
from repo_paths import SCENARIOS

from auv_ros.domains import lease_domain

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ.pop('ROS_DOMAIN_ID', None)


@pytest.fixture
def ros_domain():
    """A domain leased for one test."""
    with lease_domain() as lease:
        yield lease.domain_id


@pytest.fixture
def short_scenario(tmp_path: Path):
    """Write a shortened copy of a named scenario; returns a factory (name, duration) → path."""

    def make(name: str, duration: float, **changes: object) -> Path:
        data = yaml.safe_load((SCENARIOS / f'{name}.yaml').read_text())
        data['command_source']['duration'] = duration
        data['time_limit'] = duration + 10.0
        data['command_source']['table'] = [r for r in data['command_source']['table'] if r['t'] < duration]
        data.update(changes)
        path = tmp_path / f'{name}_short.yaml'
        path.write_text(yaml.safe_dump(data))
        return path

    return make
