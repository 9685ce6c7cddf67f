"""What every node and runner of wfm_ros shares: running a node as a process
(node_process: the network rule, init, spin, a clean stop) and starting nodes as child
processes (child_processes); DDS kept on loopback (network); the declared ROS
parameters (settings), QoS profiles and publishers (qos), services, the wire formats
(messages), file locations (paths), throttled logging, the ament index registration,
and the one module that reaches into rclpy's private API."""
