"""Shared fixtures: every test that touches ROS gets its own domain and localhost discovery."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import yaml

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ.setdefault('ROS_DOMAIN_ID', str(100 + os.getpid() % 100))

SCENARIOS = Path(__file__).resolve().parents[1] / 'config' / 'scenarios'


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
