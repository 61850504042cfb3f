"""Seas: a named sea of config/seas.yaml (``a+b`` combines named seas), a YAML file of the same
shape (``--sea PATH.yaml``), or a mapping given inline in a scenario (``sea: {current: {...},
waves: {...}}``) — all validated alike."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auv_config.errors import ConfigError
from auv_config.fields import Fields
from auv_config.files import config_dir, read_yaml
from auv_dynamics.current import CurrentParams
from auv_dynamics.waves import WaveParams


@dataclass(frozen=True)
class SeaState:
    """A sea: optional current and optional waves; ``name`` says where it came from."""

    name: str
    current: CurrentParams | None
    waves: WaveParams | None


def _current(f: Fields) -> CurrentParams:
    f.only(('speed', 'alpha_deg', 'beta_deg', 'random', 'speed_sigma', 'angle_sigma_deg',
            'time_constant', 'speed_min', 'speed_max'))
    speed_max = f.positive('speed_max', 2.0)
    return CurrentParams(
        speed=f.number('speed', low=0.0, high=speed_max),
        alpha=math.radians(f.number('alpha_deg', 0.0, low=-90.0, high=90.0)),
        beta=math.radians(f.number('beta_deg', 0.0, low=-360.0, high=360.0)),
        random=f.boolean('random', False),
        speed_sigma=f.number('speed_sigma', 0.0, low=0.0),
        angle_sigma=math.radians(f.number('angle_sigma_deg', 0.0, low=0.0)),
        time_constant=f.positive('time_constant', 300.0),
        speed_min=f.number('speed_min', 0.0, low=0.0, high=speed_max),
        speed_max=speed_max,
    )


def _waves(f: Fields) -> WaveParams:
    f.only(('hs', 'tp', 'gamma', 'direction_deg', 'components', 'ca_transverse', 'ca_axial'))
    return WaveParams(
        hs=f.positive('hs'),
        tp=f.positive('tp'),
        gamma=f.number('gamma', 3.3, low=1.0, high=10.0),
        direction=math.radians(f.number('direction_deg', 0.0, low=-360.0, high=360.0)),
        components=f.integer('components', 100, low=50, high=2000),
        ca_transverse=f.number('ca_transverse', 1.0, low=0.0),
        ca_axial=f.number('ca_axial', 0.1, low=0.0),
    )


def parse_sea(f: Fields, name: str) -> SeaState:
    """A sea mapping {current?, waves?}."""
    f.only(('current', 'waves'))
    return SeaState(name, _current(f.sub('current')) if f.has('current') else None,
                    _waves(f.sub('waves')) if f.has('waves') else None)


def named_seas() -> Fields:
    """config/seas.yaml."""
    return Fields(read_yaml(config_dir() / 'seas.yaml', 'seas'), 'seas')


def load_sea(name: str) -> SeaState:
    """A named sea (``a+b`` combines them, the later one's parts winning) or a sea file."""
    if name.endswith(('.yaml', '.yml')):
        path = Path(name)
        if not path.is_file():
            raise ConfigError(f'sea: no such file {path}')
        return parse_sea(Fields(read_yaml(path, 'sea'), f'sea {path}'), path.stem)
    seas = named_seas()
    current, waves = None, None
    for part in name.split('+'):
        if not seas.has(part):
            raise ConfigError(f'sea: unknown sea {part!r}; known: {", ".join(seas.data)} (combine with +, '
                              'or give a .yaml file)')
        sea = parse_sea(seas.sub(part), part)
        current = sea.current or current
        waves = sea.waves or waves
    return SeaState(name, current, waves)


def scenario_sea(raw: Any, where: str) -> SeaState:
    """The sea a scenario names (a string) or defines inline (a mapping)."""
    if isinstance(raw, str):
        return load_sea(raw)
    return parse_sea(Fields(raw, where), 'inline')
