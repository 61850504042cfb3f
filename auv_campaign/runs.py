"""The run list of a campaign: one ``RunSpec`` per (variant, sea, grid point, seed), each a headless
run described entirely by ``auv-sim run`` arguments, so any one of them can be repeated alone.

Model error is drawn per seed: the factor of each listed coefficient is uniform in 1 ± p/100 from
a stream keyed by the seed and the coefficient's name, so the same seed flies the same perturbed
vehicle in every sea and grid point (paired comparisons) and adding a coefficient to the list
leaves the others' draws as they were.
"""

from __future__ import annotations

import hashlib
import json
import zlib
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from auv_campaign.spec import CampaignSpec, ModelErrorDraw, run_sets


@dataclass(frozen=True)
class RunSpec:
    """One run of a campaign, self-contained (it travels to a worker)."""

    scenario: str
    sea: str
    seed: int
    sets: tuple[str, ...]
    parameters: Mapping[str, Any] = field(default_factory=dict)   # grid path → value
    factors: Mapping[str, float] = field(default_factory=dict)    # 'section.key' → model-error factor
    swap: tuple[str, str] | None = None                            # a cross variant's (plane, controller)
    wall_budget: float = 600.0

    @property
    def run_id(self) -> str:
        """A stable identity: the same run in a re-started campaign has the same id."""
        key = json.dumps([self.scenario, self.sea, self.seed, sorted(self.sets)])
        return hashlib.sha1(key.encode()).hexdigest()[:16]

    def command(self, bag: str) -> str:
        """The ``auv-sim run`` command that repeats this run alone, as a node graph recording ``bag``."""
        return repeat_command(self.scenario, self.sea, self.seed, self.sets, bag)


def repeat_command(scenario: str, sea: str, seed: int, sets: Sequence[str], bag: str) -> str:
    """``auv-sim run`` with a run's scenario, sea, seed and ``--set`` arguments, recording ``bag``."""
    options = ''.join(f" --set '{s}'" for s in sets)
    return f'auv-sim run {scenario} --sea {sea} --seed {seed}{options} --bag {bag}'


def model_error_factors(draw: ModelErrorDraw, seed: int) -> dict[str, float]:
    """The factor of each coefficient for ``seed`` (uniform in 1 ± percent/100)."""
    p = draw.percent / 100.0
    out = {}
    for name in draw.coefficients:
        rng = np.random.default_rng([seed, zlib.crc32(name.encode())])
        out[name] = round(1.0 + float(rng.uniform(-p, p)), 6)
    return out


def expand(spec: CampaignSpec) -> Iterator[RunSpec]:
    """Every run the spec lists, one after the other in a stable order (variant, sea, grid point,
    seed): a campaign of a million runs starts flying the first while the rest are still unlisted."""
    for variant in spec.variants:
        for sea in spec.seas:
            for point in spec.grid_points():
                for seed in spec.seeds:
                    factors = model_error_factors(spec.model_error, seed) if spec.model_error is not None else {}
                    yield RunSpec(variant.scenario, sea, seed, run_sets(spec, variant, sea, point, factors), point,
                                  factors, variant.swap, spec.wall_budget)
