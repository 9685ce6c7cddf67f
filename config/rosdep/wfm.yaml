# rosdep keys for the run dependencies that come from PyPI only (package.xml names them).
# Register once:  echo "yaml file://$PWD/config/rosdep/wfm.yaml" | \
#                   sudo tee /etc/ros/rosdep/sources.list.d/50-wfm.list && rosdep update
# The versions the project is tested with are pinned in requirements.lock.
python3-numba-pip:
  debian:
    pip:
      packages: [numba]
  ubuntu:
    pip:
      packages: [numba]
python3-mcap-pip:
  debian:
    pip:
      packages: [mcap]
  ubuntu:
    pip:
      packages: [mcap]
python3-mcap-ros2-support-pip:
  debian:
    pip:
      packages: [mcap-ros2-support]
  ubuntu:
    pip:
      packages: [mcap-ros2-support]
python3-rosbags-pip:
  debian:
    pip:
      packages: [rosbags]
  ubuntu:
    pip:
      packages: [rosbags]
python3-distributed-pip:
  debian:
    pip:
      packages: [distributed]
  ubuntu:
    pip:
      packages: [distributed]
python3-threadpoolctl-pip:
  debian:
    pip:
      packages: [threadpoolctl]
  ubuntu:
    pip:
      packages: [threadpoolctl]
python3-mujoco-pip:
  debian:
    pip:
      packages: [mujoco]
  ubuntu:
    pip:
      packages: [mujoco]
python3-myo-sim-pip:
  debian:
    pip:
      packages: [myo-sim]
  ubuntu:
    pip:
      packages: [myo-sim]
python3-defusedxml-pip:
  debian:
    pip:
      packages: [defusedxml]
  ubuntu:
    pip:
      packages: [defusedxml]
python3-gymnasium-pip:
  debian:
    pip:
      packages: [gymnasium]
  ubuntu:
    pip:
      packages: [gymnasium]
