"""The muscle node's own parts, below its ROS node (wfm_ros.muscle_node): the bank of
models it steps (bank), the gate every input passes before it reaches a model
(inputs), and what it publishes after each step (outputs)."""
