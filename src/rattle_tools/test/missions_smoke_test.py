#!/usr/bin/python3
"""Smoke test of the generalisation benchmark (`rattle missions`): six draws of the scenario families under
scenarios/families/ that were not used for tuning (draws 201+; tuning looked at draws 1-4), deterministic,
informative mode, unpaced in one process as the benchmark runs them, two at a time. Each must end well as the
benchmark counts it (rattle_tools.missions.classify: the goal without collision, or a correct refusal: a FAULT
naming a passage narrower than the guarantee needs, per the independent route check, at rest). A draw that does
neither fails the test with its cause."""
import concurrent.futures
import json
import os
import shutil
import subprocess
import tempfile
import unittest

from rattle_tools import family, missions, workspace

RATTLE = workspace.binary("rattle_tools", "rattle")
DRAWS = [
    ("passage", 201),
    ("passage", 202),
    ("slalom", 201),
    ("corridor", 201),
    ("corridor", 202),
    ("cluttered_node", 201),
]


def _run(folder, name, k):
    fam = family.Family(os.path.join(missions.families_folder(), name + ".yaml"))
    path, _ = fam.write(k, os.path.join(folder, name))
    with open(path.replace(".yaml", ".route.json")) as f:
        route = json.load(f)
    out = os.path.join(folder, "%s_%d" % (name, k))
    r = subprocess.run(
        [RATTLE, "run", path, "--out", out, "--deterministic", "--one-process", "--rtf", "max", "--no-figures"],
        capture_output=True,
        text=True,
        timeout=900,
    )
    summary = None
    if os.path.isfile(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    room = missions.refusal_room(out, path, summary)
    return name, k, route, summary, room, r.stdout[-1500:] + r.stderr[-1500:]


class MissionsSmokeTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_held_out_draws_end_well(self):
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda d: _run(self.tmp, *d), DRAWS))
        bad = []
        for name, k, route, summary, room, tail in results:
            outcome, detail = missions.classify(summary, route, room)
            t = (summary or {}).get("time_to_goal_s")
            print(
                "%s draw %d: %s %s (time %s s, lower bound %.1f s)"
                % (name, k, outcome, detail, "-" if t is None else "%.1f" % t, route.get("lower_bound_s") or 0.0)
            )
            if outcome == "failed":
                bad.append("%s draw %d: %s\n%s" % (name, k, detail, tail if summary is None else ""))
        self.assertEqual(bad, [], "\n".join(bad))


if __name__ == "__main__":
    unittest.main()
