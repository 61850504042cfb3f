"""Every test module's file name is unique in the tree: pytest's default import mode imports a
test module by its base name (``pythonpath = test``, no packages), so a second ``test_x.py`` in
another folder stops the run at collection."""

from __future__ import annotations

from collections import Counter

from repo_paths import ROOT


def test_no_two_test_modules_share_a_name() -> None:
    names = Counter(path.name for path in (ROOT / 'test').rglob('test_*.py'))
    assert [name for name, count in names.items() if count > 1] == []
