#!/usr/bin/python3
"""Checks `rosmsg md5` / `rossrv md5` of the ff_msgs and ff_hw_msgs types against the MD5 sums of Astrobee's
flight software."""
import subprocess
import unittest

import rostest

ASTROBEE_MD5 = {
    "ff_msgs/FamCommand": "baf174131dee1a8b03d9d5feac8aa809",
    "ff_msgs/EkfState": "543b97822b033d7199b506ad4005f134",
    "ff_msgs/ControlState": "dd5e748762051ecb9ebb52fd483eda70",
    "ff_msgs/FlightMode": "0bb389101a5f30087bd644e6596d8e8e",
    "ff_msgs/Fault": "67f951d3568a6651a818ff487dcc2650",
    "ff_msgs/FaultData": "632c6de83aa53364cbd36514ffa5c853",
    "ff_msgs/Heartbeat": "00da4d5a529de9d778f78787c87e306c",
    "ff_hw_msgs/PmcCommand": "8083cc589ac2164cf53110420a56afbd",
    "ff_hw_msgs/PmcGoal": "c19a1008fd79430a6129101bd3d34531",
    "ff_hw_msgs/PmcState": "f6e596d014574e933163c9257109f89e",
    "ff_hw_msgs/PmcStatus": "30bf7219ef968b9f13e6f6b33f65c20e",
    "ff_hw_msgs/PmcTelemetry": "a2c2effcfbf47c9a5536cf2c22e8acb6",
}
ASTROBEE_SRV_MD5 = {
    "ff_msgs/SetInertia": "bed413bb59ac0b22ecff0ffcb6e7dcc2",
}


class RosmsgMd5Test(unittest.TestCase):
    def test_md5_sums_match_astrobee(self):
        for msg_type, expected in ASTROBEE_MD5.items():
            out = subprocess.run(["rosmsg", "md5", msg_type], capture_output=True, text=True, check=True)
            self.assertEqual(out.stdout.strip(), expected, msg_type)

    def test_service_md5_sums_match_astrobee(self):
        for srv_type, expected in ASTROBEE_SRV_MD5.items():
            out = subprocess.run(["rossrv", "md5", srv_type], capture_output=True, text=True, check=True)
            self.assertEqual(out.stdout.strip(), expected, srv_type)


if __name__ == "__main__":
    rostest.rosrun("ff_msgs", "rosmsg_md5", RosmsgMd5Test)
