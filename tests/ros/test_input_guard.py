"""The input gate and the state-record layout, without ROS."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wfm_core.bags.records import STATE_COLUMNS, RecordError, pack_rows, unpack_rows
from wfm_ros.muscle.inputs import InputGuard


def _guard(n=3, timeout=0.5):
    return InputGuard(n, 0.0, 0.07, (np.full(n, 0.0035), np.full(n, 1.4)), timeout, now_s=0.0)


def test_good_values_replace_the_last_ones():
    g = _guard()
    v = g.offer("activation", [0.2, 0.5, 1.0], 1.0)
    assert (v.accepted, v.rejected, v.clamped) == (3, 0, 0)
    np.testing.assert_array_equal(g.values["activation"], [0.2, 0.5, 1.0])
    g.offer("length", 0.08, 1.0, index=1)
    np.testing.assert_array_equal(g.values["length"], [0.07, 0.08, 0.07])


@pytest.mark.parametrize("quantity", ["activation", "length"])
def test_whole_arrays_take_the_same_verdicts_as_single_values(quantity):
    """An aggregate message (a float64 array for every muscle, the node's fast path) is
    judged value by value exactly like the same values offered one at a time."""
    bad = {"activation": [0.5, math.nan, 1.5, -0.2, 1.0, 0.0], "length": [0.07, math.inf, 0.0, 3.0, 1e-4, 0.08]}
    for values in (np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]) * (0.1 if quantity == "length" else 1.0),
                   np.array(bad[quantity])):
        whole, single = _guard(6), _guard(6)
        verdict = whole.offer(quantity, values, 2.0)
        verdicts = [single.offer(quantity, float(x), 2.0, index=i) for i, x in enumerate(values)]
        np.testing.assert_array_equal(whole.values[quantity], single.values[quantity])
        np.testing.assert_array_equal(whole.received_at[quantity], single.received_at[quantity])
        assert whole.counts == single.counts
        assert verdict.accepted == sum(v.accepted for v in verdicts)
        assert verdict.clamped == sum(v.clamped for v in verdicts)


def test_non_finite_and_non_positive_are_rejected_and_counted():
    g = _guard()
    g.offer("activation", [math.nan, 0.3, math.inf], 1.0)
    np.testing.assert_array_equal(g.values["activation"], [0.0, 0.3, 0.0])
    g.offer("length", [0.0, -1.0, -math.inf], 1.0)
    np.testing.assert_array_equal(g.values["length"], [0.07, 0.07, 0.07])
    assert g.counts.rejected_nonfinite == 3
    assert g.counts.rejected_length == 2
    # Rejected values do not refresh the input's age.
    assert g.ages(2.0)["length"].tolist() == [2.0, 2.0, 2.0]


def test_out_of_range_values_are_clamped_and_counted():
    g = _guard()
    v = g.offer("activation", [1.5, -0.1, 0.4], 1.0)
    assert v.clamped == 2
    np.testing.assert_array_equal(g.values["activation"], [1.0, 0.0, 0.4])
    g.offer("length", [1e300, 1e-9, 0.07], 1.0)
    np.testing.assert_array_equal(g.values["length"], [1.4, 0.0035, 0.07])
    assert g.counts.clamped_activation == 2 and g.counts.clamped_length == 2


def test_stale_inputs_are_counted_once_per_lapse():
    g = _guard(n=1, timeout=0.5)
    assert g.check_stale(0.4) == 0
    assert g.check_stale(0.6) == 2  # neither input ever arrived
    assert g.check_stale(0.7) == 2
    assert g.counts.stale_events == 2
    g.offer("activation", 0.5, 0.8)
    assert g.check_stale(0.9) == 1
    assert g.check_stale(1.5) == 2
    assert g.counts.stale_events == 3


def test_wrong_sizes_are_errors():
    g = _guard()
    with pytest.raises(ValueError, match="2 values for 3 muscles"):
        g.offer("activation", [0.1, 0.2], 0.0)
    with pytest.raises(ValueError, match="unknown input"):
        g.offer("velocity", [0.1, 0.2, 0.3], 0.0)


def test_state_record_round_trip_and_layout_checks():
    cols = {name: np.arange(4.0) + 10 * i for i, name in enumerate(STATE_COLUMNS)}
    data = pack_rows(cols)
    offsets = [8 * i for i in range(len(STATE_COLUMNS))]
    back = unpack_rows(STATE_COLUMNS, offsets, [8] * 5, 4, 40, data)
    for name in STATE_COLUMNS:
        np.testing.assert_array_equal(back[name], cols[name][None, :])
    # A reordered layout still decodes by name.
    order = list(reversed(STATE_COLUMNS))
    table = np.column_stack([cols[n] for n in order]).astype("<f8").tobytes()
    back = unpack_rows(order, offsets, [8] * 5, 4, 40, table)
    np.testing.assert_array_equal(back["force"], cols["force"][None, :])
    with pytest.raises(RecordError, match="lacks field"):
        unpack_rows(STATE_COLUMNS[:-1], offsets[:-1], [8] * 4, 4, 32, data)
    with pytest.raises(RecordError, match="bytes"):
        unpack_rows(STATE_COLUMNS, offsets, [8] * 5, 5, 40, data)
    with pytest.raises(RecordError, match="float64"):
        unpack_rows(STATE_COLUMNS, offsets, [7] * 5, 4, 40, data)


def test_a_batch_record_round_trips_with_its_sample_times():
    """Three samples of two muscles, as a replay sends them: rows are samples."""
    from types import SimpleNamespace

    from wfm_core.bags.records import INPUT_COLUMNS, TIME_OFFSET, decode_samples

    activation = np.array([[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]])
    length = activation + 1.0
    offsets = np.array([-0.002, -0.001, 0.0])
    names = (*INPUT_COLUMNS, TIME_OFFSET)
    data = pack_rows({"activation": activation, "length": length, TIME_OFFSET: offsets[:, None]}, names)
    fields = [SimpleNamespace(name=n, offset=8 * i, datatype=8) for i, n in enumerate(names)]
    msg = SimpleNamespace(fields=fields, height=3, width=2, point_step=24, data=data, is_bigendian=False)
    per_sample, cols = decode_samples(msg, INPUT_COLUMNS, optional=(TIME_OFFSET, "reset"))
    np.testing.assert_array_equal(per_sample[TIME_OFFSET], offsets)
    np.testing.assert_array_equal(per_sample["reset"], np.zeros(3))  # absent: 0
    np.testing.assert_array_equal(cols["activation"], activation)
    np.testing.assert_array_equal(cols["length"], length)
    msg.height = 2  # three samples' bytes, two declared
    with pytest.raises(RecordError, match="bytes"):
        decode_samples(msg, INPUT_COLUMNS)
