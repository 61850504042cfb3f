"""The guidance-law registry: ``guidance.type`` of a closed-loop scenario."""

from typing import Any

from auv_config.guidance import gao2012_los_cte, guo2003_los, nguyen2020_vertical_los, underactuated_trajectory
from auv_config.registry import GuidanceEntry, Registry

GUIDANCE: Registry[GuidanceEntry[Any]] = Registry('guidance law')
GUIDANCE.register(gao2012_los_cte.ENTRY)
GUIDANCE.register(guo2003_los.ENTRY)
GUIDANCE.register(nguyen2020_vertical_los.ENTRY)
GUIDANCE.register(underactuated_trajectory.ENTRY)
