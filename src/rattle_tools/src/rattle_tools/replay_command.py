"""`rattle replay BAG`: the estimator offline over a recorded bag (rattle_estimator_replay)."""
import os
import subprocess

from rattle_tools import scenario as scenario_mod
from rattle_tools.workspace import InputError, binary


def run(args):
    if not os.path.isfile(args.bag):
        raise InputError("bag %s not found" % args.bag)
    cmd = [binary("rattle_estimator", "rattle_estimator_replay"), os.path.abspath(args.bag)]
    if args.scenario:
        path = scenario_mod.resolve(args.scenario)
        scenario_mod.load(path)
        cmd += ["--scenario", path]
    if args.robot:
        if not os.path.isfile(args.robot):
            raise InputError("robot file %s not found" % args.robot)
        cmd += ["--robot", os.path.abspath(args.robot)]
    if getattr(args, "robot_config", None):
        if not os.path.isfile(args.robot_config):
            raise InputError("robot config %s not found" % args.robot_config)
        cmd += ["--robot-config", os.path.abspath(args.robot_config)]
    if args.ns:
        cmd += ["--ns", args.ns]
    if args.json:
        cmd += ["--json", os.path.abspath(args.json)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=False)
    print(out.stdout, end="")
    if out.returncode != 0:
        message = out.stderr.strip()
        raise InputError(message[len("error: ") :] if message.startswith("error: ") else message)
    return 0
