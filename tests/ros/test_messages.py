"""The JointState bytes the recorder derives from muscle-state records: the same bytes
rosbags' typestore serialises, and messages rclpy reads back to the same values."""

from __future__ import annotations

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy")
from rclpy.serialization import deserialize_message  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from wfm_ros.runtime.messages import JointStateCdr, JointStateLayout  # noqa: E402


def _by_rosbags(stamp_ns: int, names, position, effort) -> bytes:
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    t = store.types
    msg = t["sensor_msgs/msg/JointState"](
        header=t["std_msgs/msg/Header"](stamp=t["builtin_interfaces/msg/Time"](sec=stamp_ns // 10**9,
                                                                               nanosec=stamp_ns % 10**9),
                                        frame_id=""),
        name=list(names), position=position, velocity=np.empty(0), effort=effort)
    return bytes(store.serialize_cdr(msg, "sensor_msgs/msg/JointState"))


# Names of every length mod 4 and fields empty or not, so that each padding rule is hit.
@pytest.mark.parametrize("names, n_position, n_effort", [
    (["muscle"], 1, 1), (["a"], 0, 2), (["ab", "cde"], 2, 0), (["soleus/titin", "soleus/ce", "x"], 0, 6),
    ([], 0, 0), (["mmmmmmm", "é"], 3, 3)])
def test_joint_state_bytes_are_what_rosbags_serialises(names, n_position, n_effort):
    rng = np.random.default_rng(len(names) + n_position)
    stamps = np.array([0, 1, 10**9 - 1, 1_798_032_674_806_377_455, (2**31 - 1) * 10**9 + 999_999_999])
    position = rng.normal(size=(stamps.size, n_position))
    effort = rng.normal(size=(stamps.size, n_effort))
    got = JointStateCdr(names, n_position, n_effort).many(stamps, position if n_position else None,
                                                          effort if n_effort else None)
    assert len(got) == stamps.size
    for k, stamp in enumerate(int(s) for s in stamps):
        assert got[k] == _by_rosbags(stamp, names, position[k], effort[k])
        msg = deserialize_message(got[k], JointState)
        assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == divmod(stamp, 10**9)
        assert list(msg.name) == names and msg.header.frame_id == "" and len(msg.velocity) == 0
        np.testing.assert_array_equal(msg.position, position[k])
        np.testing.assert_array_equal(msg.effort, effort[k])


def test_the_layout_gives_one_sample_or_many_alike():
    rng = np.random.default_rng(3)
    cols = {name: rng.normal(size=(4, 2)) for name in ("length", "force", "titin_force", "ce_force", "activation")}
    many = JointStateLayout.values(cols)
    for k in range(4):
        one = JointStateLayout.values({name: col[k] for name, col in cols.items()})
        for (p_many, e_many), (p_one, e_one) in zip(many, one):
            for a, b in ((p_many, p_one), (e_many, e_one)):
                assert (a is None) == (b is None)
                if a is not None:
                    np.testing.assert_array_equal(a[k], b)
    assert list(many[1][1][0]) == [cols["titin_force"][0, 0], cols["ce_force"][0, 0],
                                   cols["titin_force"][0, 1], cols["ce_force"][0, 1]]
