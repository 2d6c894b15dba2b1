"""Paths of the catkin workspace and its built binaries."""
import os
import socket

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEVEL = os.path.join(ROOT, "devel")
SCENARIOS = os.path.join(ROOT, "scenarios")
LAUNCH = os.path.join(ROOT, "launch")


class InputError(Exception):
    """Bad input from the user: the `rattle` command exits 2 with this message."""


def binary(package, name):
    """Absolute path of an executable built into devel/lib/<package>/."""
    path = os.path.join(DEVEL, "lib", package, name)
    if not os.access(path, os.X_OK):
        raise InputError("%s is not built (run `make build`)" % path)
    return path


def free_port():
    """A TCP port on localhost that is free now (for a private ROS master)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]
