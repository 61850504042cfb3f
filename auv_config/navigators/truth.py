"""``navigation: {type: truth}``: the estimate is the plant's ground truth (controller-only studies)."""

from __future__ import annotations

from auv_config.fields import Fields
from auv_config.registry import BuildContext, NavigatorEntry
from auv_guidance.truth_navigator import TruthNavigator


def parse(f: Fields, ctx: BuildContext) -> None:
    f.only(('type', 'stale_timeout'))


ENTRY = NavigatorEntry(name='truth', parse=parse, build=lambda _params, _ctx: TruthNavigator(),
                       reads=lambda _params: TruthNavigator.reads)
