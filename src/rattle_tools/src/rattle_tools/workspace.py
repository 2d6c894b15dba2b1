"""Where the workspace's packages, executables, launch files and scenarios are: found through the
ROS package path and catkin's workspaces, so the same code works from a devel space and from an
install space with no source tree."""
import os
import random
import socket

import rospkg
from catkin.find_in_workspaces import find_in_workspaces


class InputError(Exception):
    """Bad input from the user: the `rattle` command exits 2 with this message."""


def package_dir(package):
    """The package's share folder (its source folder in a devel space)."""
    try:
        return rospkg.RosPack().get_path(package)
    except rospkg.ResourceNotFound:
        raise InputError("package %s not found (source devel/setup.bash or install/setup.bash)" % package)


def bringup_path(*parts):
    """A path inside rattle_bringup (launch/, scenarios/, rviz/)."""
    return os.path.join(package_dir("rattle_bringup"), *parts)


def binary(package, name):
    """Absolute path of an executable of `package` (devel/lib/PKG or install/lib/PKG)."""
    for path in find_in_workspaces(search_dirs=["libexec"], project=package, path=name):
        if os.access(path, os.X_OK):
            return path
    raise InputError("%s of package %s is not built (run `make build`)" % (name, package))


def _ephemeral_range():
    """The kernel's range for ports bound to 0 (every ROS node's XML-RPC and TCPROS servers)."""
    try:
        with open("/proc/sys/net/ipv4/ip_local_port_range") as f:
            low, high = (int(v) for v in f.read().split())
        return low, high
    except (OSError, ValueError):
        return 32768, 60999


def free_port():
    """A TCP port on localhost that is free now (for a private ROS master), drawn below the ephemeral
    range: a port the kernel handed out and took back could be handed to a node of a run next to this one
    before this run's master binds it (two `rattle faults` at once: "Unable to start XML-RPC server, port
    33983 is already in use")."""
    low, _ = _ephemeral_range()
    first, last = 20000, max(20001, min(low, 65536) - 1)
    rng = random.SystemRandom()
    for _ in range(200):
        port = rng.randint(first, last)
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:  # all taken: the kernel's choice
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]
