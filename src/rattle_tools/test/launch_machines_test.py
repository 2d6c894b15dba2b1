#!/usr/bin/python3
"""rattle_fsw.launch declares its hosts as FSW's astrobee.launch declares its own (nasa/astrobee
astrobee/launch/astrobee.launch: user "astrobee", env-loader /opt/astrobee/env_wrapper.sh, timeout 10 s), and
the bridge asks for no flight mode unless told to (FSW has no mob/set_flight_mode: its choreographer
publishes flight modes on motion goals). Read with roslaunch's own loader, no master."""
import unittest

import roslaunch.config
import roslaunch.xmlloader

from rattle_tools import workspace

LAUNCH = workspace.bringup_path("launch", "rattle_fsw.launch")


def load(*args):
    loader = roslaunch.xmlloader.XmlLoader()
    return roslaunch.config.load_config_default(
        [(LAUNCH, ["scenario:=/tmp/none.yaml"] + list(args))], None, loader=loader, verbose=False
    )


class LaunchMachinesTest(unittest.TestCase):
    def test_local_by_default(self):
        config = load()
        llp = config.machines["rattle_llp"]
        self.assertEqual(llp.address, "localhost")
        self.assertNotEqual(llp.env_loader, "/opt/astrobee/env_wrapper.sh")  # roslaunch's own default
        self.assertFalse(llp.user)

    def test_remote_halves_as_fsw_declares_them(self):
        config = load("llp_address:=10.42.0.4", "mlp_address:=10.42.0.5")
        for name, address in (("rattle_llp", "10.42.0.4"), ("rattle_mlp", "10.42.0.5")):
            m = config.machines[name]
            self.assertEqual(m.address, address)
            self.assertEqual(m.user, "astrobee")
            self.assertEqual(m.env_loader, "/opt/astrobee/env_wrapper.sh")
            self.assertEqual(m.timeout, 10.0)
        nodes = {n.name: n for n in config.nodes}
        self.assertEqual(nodes["estimator"].machine_name, "rattle_llp")
        self.assertEqual(nodes["global_planner"].machine_name, "rattle_mlp")

    def test_bridge_asks_for_no_flight_mode_on_the_robot(self):
        config = load()
        self.assertIs(config.params["/handover/set_flight_mode"].value, False)


if __name__ == "__main__":
    unittest.main()
