"""What a node that steps in real time needs (muscle_node, body_node): a fixed-rate tick
thread (ticker), inputs taken latest-first and their losses counted (intake), which
message stamps a step (stamps), the clock of sim time (time_source), the achieved rate
and jitter (step_stats) and their /diagnostics status (diagnostics). No model here."""
