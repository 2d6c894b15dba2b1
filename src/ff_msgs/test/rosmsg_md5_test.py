#!/usr/bin/python3
"""Checks `rosmsg md5` of the ff_msgs types against the MD5 sums of Astrobee's flight software."""
import subprocess
import unittest

import rostest

ASTROBEE_MD5 = {
    "ff_msgs/FamCommand": "baf174131dee1a8b03d9d5feac8aa809",
    "ff_msgs/EkfState": "543b97822b033d7199b506ad4005f134",
    "ff_msgs/ControlState": "dd5e748762051ecb9ebb52fd483eda70",
}


class RosmsgMd5Test(unittest.TestCase):
    def test_md5_sums_match_astrobee(self):
        for msg_type, expected in ASTROBEE_MD5.items():
            out = subprocess.run(["rosmsg", "md5", msg_type], capture_output=True, text=True, check=True)
            self.assertEqual(out.stdout.strip(), expected, msg_type)


if __name__ == "__main__":
    rostest.rosrun("ff_msgs", "rosmsg_md5", RosmsgMd5Test)
