"""Python parts of the simulator's FSW stand-ins."""
