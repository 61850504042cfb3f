"""The per-step store of records: typed columns laid out from the record's fields, preallocated,
sized by the first record, read back in time order as a bag is."""

from __future__ import annotations

import numpy as np

from auv_bag.series import RecordSeries
from auv_msgs_py.types import MODE_NAMES, AdaptiveState, GuidanceOutput, Mode, SlidingState


def _guidance(k: int, mode: Mode) -> GuidanceOutput:
    return GuidanceOutput(k, mode, 0.1 * k, 0.0, 0.0, 0.5, 10.0, (k, -k), 2.0 * k, 6.0, 0.0)


def test_columns_are_typed_from_the_fields() -> None:
    s = RecordSeries(GuidanceOutput, 4)
    for k, mode in enumerate((Mode.CTE, Mode.LOS, Mode.CTE)):
        assert s.append(0.05 * k, _guidance(k, mode))
    assert len(s) == 3 and s.t.tolist() == [0.0, 0.05, 0.1]
    assert s['waypoint'].dtype == np.int64 and s['waypoint'].tolist() == [0, 1, 2]
    assert s['mode'].tolist() == [MODE_NAMES.index('cte'), MODE_NAMES.index('los'), MODE_NAMES.index('cte')]
    assert s['reference'].shape == (3, 2) and s['reference'][2].tolist() == [2.0, -2.0]
    assert np.isnan(s['desired_pitch']).all()
    flags = RecordSeries(SlidingState, 2)
    flags.append(0.0, SlidingState(1.0, 2.0, 3.0, False, 'stop'))
    assert flags['feasible'].dtype == np.bool_ and flags['mode'].tolist() == ['stop']


def test_the_first_record_sizes_a_numbered_field_and_a_misfit_is_skipped() -> None:
    s = RecordSeries(AdaptiveState, 3)
    assert s.append(0.0, AdaptiveState((1.0, 2.0), (3.0, 4.0, 5.0), True))
    assert not s.append(0.1, AdaptiveState((1.0,), (3.0, 4.0, 5.0), True))
    assert s.append(0.2, AdaptiveState((6.0, 7.0), (8.0, 9.0, 10.0), False))
    assert s['errors'].tolist() == [[1.0, 2.0], [6.0, 7.0]] and s['active'].tolist() == [True, False]


def test_a_full_series_grows_and_sorting_keeps_the_last_row_of_a_stamp() -> None:
    s = RecordSeries(GuidanceOutput, 1)
    for t, k in ((0.2, 1), (0.1, 2), (0.2, 3), (0.0, 4)):
        s.append(t, _guidance(k, Mode.CTE))
    ordered = s.sorted()
    assert ordered.t.tolist() == [0.0, 0.1, 0.2] and ordered['waypoint'].tolist() == [4, 2, 3]
