"""Where the configuration lives and how a YAML file is read."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml

from auv_config.errors import ConfigError


def config_dir() -> Path:
    """The config/ folder: $AUV_GNC_CONFIG, the source checkout, or the ament share dir."""
    env = os.environ.get('AUV_GNC_CONFIG')
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[1] / 'config'
    if here.is_dir():
        return here
    try:
        from ament_index_python.packages import get_package_share_directory
    except ImportError as exc:
        raise ConfigError('cannot find config/: set AUV_GNC_CONFIG') from exc
    return Path(get_package_share_directory('auv_gnc')) / 'config'


def read_yaml(path: Path, what: str) -> Any:
    """The YAML document at ``path``; ``what`` names it in errors."""
    try:
        text = path.read_text(encoding='utf-8')
    except OSError as exc:
        raise ConfigError(f'{what}: cannot read {path}: {exc.strerror}') from exc
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(f'{what}: invalid YAML in {path}: {exc}') from exc
