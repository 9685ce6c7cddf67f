"""wfm_ros: the ROS 2 (rclpy) face of wfm_core. Nodes arrive with the muscle_node issue."""
