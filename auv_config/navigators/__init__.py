"""The navigator registry: ``navigation.type`` of a closed-loop scenario."""

from typing import Any

from auv_config.navigators import dead_reckoning, ekf, truth
from auv_config.registry import NavigatorEntry, Registry

NAVIGATORS: Registry[NavigatorEntry[Any]] = Registry('navigator')
NAVIGATORS.register(dead_reckoning.ENTRY)
NAVIGATORS.register(truth.ENTRY)
NAVIGATORS.register(ekf.ENTRY)
