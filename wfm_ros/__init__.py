"""wfm_ros: the ROS 2 (rclpy) face of wfm_core: muscle_node (and its lifecycle twin), the
ramp protocol node, the bag recorder, body_node and joint_controller, and the runners
that start them together (replay, body_loop); docs/ros.md."""
