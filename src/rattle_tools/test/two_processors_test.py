#!/usr/bin/python3
"""Two processors, as on the robot: RATTLE's LLP-like half (with the simulator, FSW's stand-ins and the
bridge) in one network namespace, its MLP-like half (planners, coordinator) in another, joined by a veth
pair, each side with its own ROS_IP and one ROS master on the LLP side. iss_default must reach the goal
across them without collision, with the coordinator's and planners' messages coming from the other host.
Needs root and network namespaces (ip netns; sysfs mounted): without them it skips, saying what is missing.
The namespaces and the veth pair are made for the test and removed after it, also when making them failed."""
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from rattle_tools import bag_data, summary, workspace
from rattle_tools import scenario as scenario_mod

LLP_IP, MLP_IP, PORT = "10.231.7.1", "10.231.7.2", 11507
# What ip says where the machine cannot make namespaces (no capability; no sysfs in a chroot).
_NO_NAMESPACES = ("Operation not permitted", "Permission denied", "sysfs", "mount", "No such file or directory")


def sh(*args):
    subprocess.run(list(args), check=True, capture_output=True, text=True)


class TwoProcessorsTest(unittest.TestCase):
    def setUp(self):
        self.procs = []
        self.tmp = tempfile.mkdtemp()
        tag = str(os.getpid() % 100000)
        self.llp, self.mlp = "rattle_llp" + tag, "rattle_mlp" + tag
        self.veth = ("rl" + tag, "rm" + tag)
        if os.geteuid() != 0:
            self._skip("needs root (it makes two network namespaces with ip netns); running as uid %d" % os.geteuid())
        if shutil.which("ip") is None:
            self._skip("needs the ip command (iproute2)")
        try:
            sh("ip", "netns", "add", self.llp)
            sh("ip", "netns", "add", self.mlp)
            sh("ip", "link", "add", self.veth[0], "type", "veth", "peer", "name", self.veth[1])
            sh("ip", "link", "set", self.veth[0], "netns", self.llp)
            sh("ip", "link", "set", self.veth[1], "netns", self.mlp)
            for ns, dev, ip in ((self.llp, self.veth[0], LLP_IP), (self.mlp, self.veth[1], MLP_IP)):
                sh("ip", "netns", "exec", ns, "ip", "addr", "add", ip + "/24", "dev", dev)
                sh("ip", "netns", "exec", ns, "ip", "link", "set", dev, "up")
                sh("ip", "netns", "exec", ns, "ip", "link", "set", "lo", "up")
        except subprocess.CalledProcessError as e:
            # A container without the capability, or a chroot without sysfs: the machine, not the test's subject,
            # skips; any other failure of the set-up is one.
            said = (e.stderr or "").strip()
            if not any(m in said for m in _NO_NAMESPACES):
                self._remove_namespaces()
                shutil.rmtree(self.tmp, ignore_errors=True)
                raise
            self._skip("needs network namespaces: `%s` failed (exit %d): %s" % (" ".join(e.cmd), e.returncode, said))

    def _skip(self, why):
        self._remove_namespaces()
        shutil.rmtree(self.tmp, ignore_errors=True)
        self.skipTest(why)

    def _remove_namespaces(self):
        if shutil.which("ip") is None:
            return
        for ns in (self.llp, self.mlp):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)
        # A veth end not yet moved into a namespace stays in the host's (its peer goes with it).
        subprocess.run(["ip", "link", "del", self.veth[0]], capture_output=True)

    def tearDown(self):
        for p in self.procs:
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
                try:
                    p.wait(30)
                except subprocess.TimeoutExpired:
                    p.kill()
        self._remove_namespaces()
        shutil.rmtree(self.tmp, ignore_errors=True)

    def _launch(self, ns, ip, log, *args):
        env = dict(
            os.environ,
            ROS_MASTER_URI="http://%s:%d" % (LLP_IP, PORT),
            ROS_IP=ip,
            ROS_LOG_DIR=os.path.join(self.tmp, "logs_" + ns),
            ROS_HOME=os.path.join(self.tmp, "home_" + ns),
        )
        env.pop("ROS_HOSTNAME", None)
        out = open(os.path.join(self.tmp, log), "w")
        p = subprocess.Popen(
            ["ip", "netns", "exec", ns, "roslaunch", "--screen"] + list(args),
            stdout=out,
            stderr=subprocess.STDOUT,
            env=env,
        )
        self.procs.append(p)
        return p

    def test_iss_default_across_two_hosts(self):
        scenario_path = scenario_mod.resolve("iss_default")
        scenario = scenario_mod.load(scenario_path)
        bag = os.path.join(self.tmp, "run.bag")
        llp = self._launch(
            self.llp,
            LLP_IP,
            "llp.log",
            "-p",
            str(PORT),
            workspace.bringup_path("launch", "iss_rattle.launch"),
            "scenario:=" + scenario_path,
            "real_time_factor:=5",
            "mlp:=false",
            "record:=true",
            "bag:=" + bag,
            "stop_time:=%g" % (scenario["duration_limit"] + 45),
        )
        time.sleep(5.0)  # the master comes up with the LLP side
        mlp = self._launch(
            self.mlp,
            MLP_IP,
            "mlp.log",
            workspace.bringup_path("launch", "rattle_fsw.launch"),
            "scenario:=" + scenario_path,
            "llp:=false",
            "bridge:=false",
            "shutdown_when_finished:=true",
            "mlp_required:=true",
        )
        # The MLP-like manager runs on the other host and publishes the plans and the coordinator's phases.
        info = ""
        for _ in range(30):
            time.sleep(2.0)
            env = dict(os.environ, ROS_MASTER_URI="http://%s:%d" % (LLP_IP, PORT), ROS_IP=LLP_IP)
            info = subprocess.run(
                ["ip", "netns", "exec", self.llp, "rosnode", "info", "/rattle_mlp"],
                capture_output=True,
                text=True,
                env=env,
            ).stdout
            if "/rattle/local_plan" in info:
                break
        self.assertIn("http://%s:" % MLP_IP, info)
        for topic in ("/rattle/global_plan", "/rattle/local_plan", "/rattle/status"):
            self.assertIn(topic, info.split("Subscriptions:")[0])
        self.assertIn("/gnc/ekf", info.split("Subscriptions:")[1])
        # The coordinator shuts its (required) manager down 3 s after DONE or FAULT: the MLP side exits.
        mlp.wait(timeout=(scenario["duration_limit"] + 45) / 5.0 + 120)
        llp.send_signal(signal.SIGINT)
        llp.wait(timeout=60)
        with open(os.path.join(self.tmp, "mlp.log")) as f:
            mlp_log = f.read()
        self.assertTrue(os.path.isfile(bag), "no bag; MLP side said:\n" + mlp_log[-3000:])
        data = bag_data.read(bag)
        s = summary.summarize(data, scenario, "informative", 1.0, scenario["seed"])
        print(json.dumps({k: s[k] for k in ("reached_goal", "time_to_goal_s", "min_clearance_m", "collisions")}))
        story = "\n".join(
            line for line in mlp_log.splitlines() if "rattle coordinator" in line or "rattle_planner" in line
        )
        self.assertTrue(s["reached_goal"], story[-4000:])
        self.assertEqual(s["collisions"], 0)
        self.assertGreaterEqual(s["coordinator"]["local_plans"], 5)
        self.assertTrue(s["coordinator"]["done"])


if __name__ == "__main__":
    unittest.main()
