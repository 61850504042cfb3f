"""The Gao 2012 end-of-run regression record: every Gao scenario × sea at seed 1, headless.

``python test/regression_runs.py`` rewrites ``test/fixtures/gao2012_seed1.json`` (only do that
when a change of the arithmetic is intended and explained); ``test_regression.py`` compares
headless and in-process graph runs with it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import sys
from pathlib import Path

import numpy as np

FIXTURE = Path(__file__).resolve().parent / 'fixtures' / 'gao2012_seed1.json'
SCENARIOS = ('gao2012_s_route', 'gao2012_z_depth', 'gao2012_3d')
SEAS = ('calm', 'current', 'waves')


def digest(array: np.ndarray) -> str:
    """sha256 of an array's float64 bytes (bit for bit)."""
    return hashlib.sha256(np.ascontiguousarray(array, dtype=np.float64).tobytes()).hexdigest()


def plain(value: object) -> object:
    """A metrics dataclass as JSON-ready data (NaN as the string 'nan')."""
    if dataclasses.is_dataclass(value):
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    return value


def record(scenario: str, sea: str) -> dict[str, object]:
    """Metrics and trajectory hashes of one headless run."""
    from auv_config.scenario import load_scenario
    from auv_sim.headless import headless_metrics, run_headless

    sc = load_scenario(scenario, sea=sea, seed=1)
    res = run_headless(sc)
    return {
        'steps': len(res.t),
        'complete': bool(res.complete),
        'truth_sha256': digest(res.x),
        'final_state': [float(v) for v in res.x[-1]],
        'metrics': plain(headless_metrics(res, sc)),
    }


def main() -> int:
    out = {f'{s}/{sea}': record(s, sea) for s in SCENARIOS for sea in SEAS}
    FIXTURE.write_text(json.dumps(out, indent=1, sort_keys=True) + '\n')
    print(f'wrote {FIXTURE} ({len(out)} runs)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
