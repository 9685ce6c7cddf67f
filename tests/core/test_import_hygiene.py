"""`import wfm_core` must not import rclpy, mcap or message packages."""

from tests.helpers import modules_loaded_by


def test_core_does_not_import_ros():
    loaded = modules_loaded_by("wfm_core, wfm_core.cli, wfm_core.reference, wfm_core.experiments, wfm_core.plotting",
                               ("rclpy", "mcap", "mcap_ros2", "std_msgs", "rosbags", "builtin_interfaces"))
    assert not loaded, loaded

def test_the_bag_library_names_load_on_first_use():
    from wfm_core import bags
    from wfm_core.bags.layout import BagError
    from wfm_core.bags.reader import read_bag

    assert bags.BagError is BagError and bags.read_bag is read_bag
    assert set(bags.__all__) <= set(dir(bags)) and "state_series" in bags.__all__
    try:
        bags.no_such_name  # noqa: B018
    except AttributeError as exc:
        assert "no_such_name" in str(exc)
    else:
        raise AssertionError("an unknown name was not refused")
