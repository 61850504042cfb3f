"""Where the tests find the repository's files, wherever a test module lives under test/."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / 'config'
SCENARIOS = CONFIG / 'scenarios'
