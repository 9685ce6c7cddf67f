<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- The repository is one ament_python package: `colcon build` in a Jazzy workspace installs
     wfm_core and wfm_ros, the executables in lib/wfm_ros and config/ in share/wfm_ros,
     so `ros2 run wfm_ros muscle_node` works. The version must be wfm_core.__version__ (tested). -->
<package format="3">
  <name>wfm_ros</name>
  <version>0.1.0</version>
  <description>Titin-based muscle models (winding filament, series-titin, Hill) served over ROS 2: muscle_node, ramp_protocol_node and the wfm command.</description>
  <maintainer email="wfm@example.org">wfm developers</maintainer>
  <license>Apache-2.0</license>

  <!-- Every run dependency (tested against pyproject.toml). The -pip keys are defined in
       config/rosdep/wfm.yaml (PyPI only); the versions tested are in requirements.lock. -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-numba-pip</exec_depend>
  <exec_depend>python3-mcap-pip</exec_depend>
  <exec_depend>python3-mcap-ros2-support-pip</exec_depend>
  <exec_depend>python3-rosbags-pip</exec_depend>
  <exec_depend>python3-distributed-pip</exec_depend>
  <exec_depend>python3-threadpoolctl-pip</exec_depend>
  <exec_depend>python3-mujoco-pip</exec_depend>
  <exec_depend>python3-myo-sim-pip</exec_depend>
  <exec_depend>python3-defusedxml-pip</exec_depend>
  <exec_depend>python3-gymnasium-pip</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
