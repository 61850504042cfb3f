"""The controller registry: ``controllers.<plane>.type`` of a closed-loop scenario."""

from typing import Any

from auv_config.controllers import (
    depth_pd,
    gao2012_depth_smc,
    gao2012_heading_smc,
    guo2003,
    nguyen2020,
    underactuated_smc,
)
from auv_config.registry import ControllerEntry, Registry

CONTROLLERS: Registry[ControllerEntry[Any]] = Registry('controller')
CONTROLLERS.register(gao2012_heading_smc.ENTRY)
CONTROLLERS.register(gao2012_depth_smc.ENTRY)
CONTROLLERS.register(depth_pd.ENTRY)
CONTROLLERS.register(guo2003.SMFLC_ENTRY)
CONTROLLERS.register(guo2003.CRISP_ENTRY)
CONTROLLERS.register(nguyen2020.PITCH_ENTRY)
CONTROLLERS.register(nguyen2020.SPEED_ENTRY)
CONTROLLERS.register(underactuated_smc.ENTRY)
