"""Model state layouts: each model's own state maps onto the contract's 6-DOF view by its names."""

from __future__ import annotations

from enum import IntEnum

import pytest

from auv_dynamics.models import MODELS, StateLayout
from auv_msgs_py.state import NAMES, SIZE, View


@pytest.mark.parametrize('name', sorted(MODELS))
def test_a_state_goes_to_the_view_by_name_and_back(name: str) -> None:
    """Every state entry lands on the view entry of its name, the others are zero, and the view of
    a state gives that state back."""
    layout = MODELS[name].state
    x = [float(k + 1) for k in range(len(layout.names))]
    view = list(layout.to_view(x))
    assert len(view) == SIZE
    placed = {View[n.upper()]: value for n, value in zip(layout.names, x, strict=True)}
    assert view == [placed.get(m, 0.0) for m in View]
    assert layout.initial(view) == x
    assert set(layout.names) <= set(NAMES)


def test_a_view_map_that_disagrees_with_the_names_is_refused() -> None:
    class Swapped(IntEnum):
        U = 0
        R = 1

    with pytest.raises(ValueError, match='Swapped'):
        StateLayout.of(Swapped, lambda x: [x[1], 0.0, 0.0, 0.0, 0.0, x[0]] + [0.0] * 6)
