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


def test_records_wait_in_a_buffer_and_every_read_sees_them_all() -> None:
    """Appends are written into the columns a buffer at a time (``PENDING``): a read between two
    appends, a full buffer and a growth all give the records appended, in order."""
    from auv_bag.series import PENDING

    n = 2 * PENDING + 7
    s = RecordSeries(GuidanceOutput, PENDING + 3)   # grows once
    for k in range(n):
        assert s.append(0.05 * k, _guidance(k, Mode.LOS if k % 3 else Mode.CTE))
        if k in (0, 5, PENDING - 1, PENDING + 4):
            assert s['waypoint'].tolist() == list(range(k + 1))
    assert len(s) == n and s['cross_track_error'].tolist() == [0.1 * k for k in range(n)]
    assert s['reference'].tolist() == [[k, -k] for k in range(n)]
    assert s['mode'].tolist() == [MODE_NAMES.index('los' if k % 3 else 'cte') for k in range(n)]
    assert s.sorted()['waypoint'].tolist() == list(range(n))
