"""The closed-loop pipeline: the stages between the sensors and the actuators (navigation,
mission, guidance, control, command limiting) as plain objects, so that each node wraps one
stage and the headless runner chains the same stages in a loop."""
