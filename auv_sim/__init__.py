"""The run tools of auv_gnc: the headless runner, the launcher and the `auv-sim` CLI."""
