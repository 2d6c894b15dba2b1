#!/usr/bin/python3
"""`rattle campaign` on dask.distributed, on a short scenario (a 0.4 m hop in free space, flown through FSW):
- through `--scheduler`: a `dask-scheduler` and two `dask-worker` processes on the loopback address; one
  worker is killed (its whole process group, SIGKILL) while it flies a run, and the campaign still ends with
  4 complete runs, the lost one run again on the other worker;
- `--resume`: a campaign interrupted with Ctrl-C (SIGINT) after its first run completed keeps that run, and
  the resumed campaign runs only the missing ones."""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import psutil
import rostest
import yaml

from rattle_tools import scenario as scenario_mod, workspace

RATTLE = workspace.binary("rattle_tools", "rattle")
MODES = ("informative", "non-informative")


def write_hop_scenario(folder):
    """iss_default with no obstacle and the goal 0.4 m from the start: a short run through FSW."""
    with open(scenario_mod.resolve("iss_default")) as f:
        text = yaml.safe_load(f)
    text["name"] = "hop"
    text["obstacles"] = []
    text["goal"]["position"] = [10.9, -9.2, 4.8]
    text["goal"]["orientation"] = [0, 0, 0, 1]
    text["duration_limit"] = 120
    path = os.path.join(folder, "hop.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(text, f, sort_keys=False)
    return path


def _runs_complete(out, delivered=False):
    """The runs with a complete folder in `out` ("informative/seed_1"); with `delivered`, also those a worker
    finished and moved next to their folder (seed_1.delivered) that the campaign had not yet put in place."""
    return sorted(
        "%s/%s" % (m, d.split(".")[0])
        for m in MODES
        if os.path.isdir(os.path.join(out, m))
        for d in os.listdir(os.path.join(out, m))
        if ("." not in d or (delivered and d.endswith(".delivered")))
        and os.path.isfile(os.path.join(out, m, d, "summary.json"))
    )


def _flying(pid):
    """Whether the worker process `pid` has a roslaunch among its descendants (a run in flight)."""
    try:
        return any(
            p.name() == "roslaunch" or "roslaunch" in " ".join(p.cmdline()[:2])
            for p in psutil.Process(pid).children(recursive=True)
        )
    except psutil.Error:
        return False


def _running(pid):
    try:
        return psutil.Process(pid).status() != psutil.STATUS_ZOMBIE
    except psutil.Error:
        return False


class CampaignOnDask(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.scenario = write_hop_scenario(self.tmp)
        self.procs = []

    def tearDown(self):
        for p in self.procs:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait()
        shutil.rmtree(self.tmp, ignore_errors=True)

    def _start(self, cmd, log, env=None):
        p = subprocess.Popen(
            cmd,
            stdout=open(os.path.join(self.tmp, log), "w"),
            stderr=subprocess.STDOUT,
            start_new_session=True,
            env=env,
        )
        self.procs.append(p)
        return p

    def test_scheduler_and_two_workers_one_killed_mid_run(self):
        port = workspace.free_port()
        address = "tcp://127.0.0.1:%d" % port
        # The scheduler hands a crashed run back to the client at once (allowed-failures 0), which submits it
        # again: rattle's one retry, the same on any scheduler.
        env = dict(os.environ, DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="0")
        self._start(
            ["dask-scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], "scheduler.log", env
        )
        workers = [
            self._start(
                [
                    "dask-worker",
                    address,
                    "--host",
                    "127.0.0.1",
                    "--nthreads",
                    "1",
                    "--nworkers",
                    "1",
                    "--no-dashboard",
                    "--name",
                    "w%d" % i,
                ],
                "worker%d.log" % i,
            )
            for i in range(2)
        ]
        out = os.path.join(self.tmp, "campaign")
        campaign = subprocess.Popen(
            [RATTLE, "campaign", self.scenario, "--seeds", "2", "--rtf", "5", "--out", out, "--scheduler", address],
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
        )
        # Kill worker 0 (nanny, worker and everything they started) once it has flown a run for 5 s.
        deadline, since = time.monotonic() + 180, None
        while time.monotonic() < deadline and campaign.poll() is None:
            if _flying(workers[0].pid):
                since = since or time.monotonic()
                if time.monotonic() - since > 5.0:
                    break
            time.sleep(0.5)
        self.assertIsNone(campaign.poll(), "the campaign ended before a worker could be killed")
        self.assertIsNotNone(since, "worker 0 never ran a run")
        tree = [p.pid for p in psutil.Process(workers[0].pid).children(recursive=True)]
        os.killpg(workers[0].pid, signal.SIGKILL)
        stdout, _ = campaign.communicate(timeout=400)
        self.assertEqual(campaign.returncode, 0, stdout[-4000:])
        self.assertIn("lost", stdout)  # the killed worker's run was reported and submitted again
        self.assertEqual(
            _runs_complete(out),
            ["informative/seed_1", "informative/seed_2", "non-informative/seed_1", "non-informative/seed_2"],
        )
        with open(os.path.join(out, "campaign.json")) as f:
            campaign_json = json.load(f)
        self.assertEqual(len(campaign_json["runs"]), 4)
        self.assertEqual(max(r.get("attempts", 1) for r in campaign_json["runs"]), 2)
        for mode in MODES:
            self.assertEqual(campaign_json["modes"][mode]["reached_without_collision"], 2, mode)
        # Nothing the killed worker started outlives it (its run dies with it, and the run's roslaunch too).
        deadline = time.monotonic() + 40.0
        while True:
            alive = [pid for pid in tree if _running(pid)]
            if not alive or time.monotonic() > deadline:
                break
            time.sleep(0.5)
        self.assertEqual(alive, [], "processes of the killed worker still running")

    def test_resume_after_ctrl_c_runs_only_the_missing(self):
        out = os.path.join(self.tmp, "campaign")
        cmd = [RATTLE, "campaign", self.scenario, "--seeds", "1", "--rtf", "5", "--out", out, "--jobs", "1"]
        first = subprocess.Popen(
            cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True
        )
        deadline = time.monotonic() + 180
        while time.monotonic() < deadline and not _runs_complete(out + ".partial"):
            time.sleep(0.5)
        done_first = _runs_complete(out + ".partial")
        self.assertEqual(len(done_first), 1, "no run completed before the interrupt")
        os.killpg(first.pid, signal.SIGINT)  # Ctrl-C: the terminal's whole foreground group
        stdout, _ = first.communicate(timeout=120)
        self.assertNotEqual(first.returncode, 0)
        self.assertIn("--resume", stdout)
        self.assertFalse(os.path.exists(out))
        kept = sorted(set(_runs_complete(out + ".partial", delivered=True)))  # --resume puts delivered ones in place
        self.assertEqual(kept[:1], done_first)
        summary = os.path.join(out + ".partial", done_first[0], "summary.json")
        mtime = os.stat(summary).st_mtime

        second = subprocess.run(cmd + ["--resume"], capture_output=True, text=True, timeout=400)
        self.assertEqual(second.returncode, 0, second.stdout[-4000:] + second.stderr[-2000:])
        self.assertIn("resumed: %d complete, %d to run" % (len(kept), 2 - len(kept)), second.stdout)
        done_lines = re.findall(r"^\s+(?:informative|non-informative)/seed_\d+\s*:", second.stdout, re.M)
        self.assertEqual(len(done_lines), 2 - len(kept), second.stdout[-4000:])  # one line per run done
        self.assertEqual(len(_runs_complete(out)), 2)
        self.assertEqual(os.stat(os.path.join(out, done_first[0], "summary.json")).st_mtime, mtime)
        self.assertFalse(os.path.exists(out + ".partial"))
        with open(os.path.join(out, "campaign.json")) as f:
            self.assertEqual(len(json.load(f)["runs"]), 2)


if __name__ == "__main__":
    rostest.rosrun("rattle_tools", "campaign_dask", CampaignOnDask, sys.argv)
