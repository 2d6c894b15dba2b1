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
ISS_LAUNCH = workspace.bringup_path("launch", "iss_rattle.launch")
# In deterministic mode these components' gnc/ekf callbacks wait (each holding a manager thread) while their
# workers compute: the one-process manager needs threads for them and for the rest (FSW's FAM stand-in, the
# coordinator's heartbeat, the bridge), or a long plan starves FSW's FAM of its commands.
BLOCKING_IN_DETERMINISTIC_MODE = ("global_planner", "local_planner", "control")


def load(*args, launch=LAUNCH):
    loader = roslaunch.xmlloader.XmlLoader()
    return roslaunch.config.load_config_default([(launch, ["scenario:=/tmp/none.yaml"] + list(args))], None,
                                                loader=loader, verbose=False)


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

    def test_the_one_process_manager_has_threads_beyond_the_blocking_components(self):
        config = load("one_process:=true", "deterministic:=true", launch=ISS_LAUNCH)
        nodes = {n.name for n in config.nodes}
        self.assertTrue(set(BLOCKING_IN_DETERMINISTIC_MODE) <= nodes)
        threads = [p.value for k, p in config.params.items() if k.endswith("/num_worker_threads")]
        self.assertEqual(len(threads), 1)
        self.assertGreaterEqual(threads[0], len(BLOCKING_IN_DETERMINISTIC_MODE) + 2)


if __name__ == "__main__":
    unittest.main()
