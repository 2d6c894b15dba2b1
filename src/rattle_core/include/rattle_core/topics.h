#pragma once
// Topic names, relative to the robot namespace (but /clock and /diagnostics, global as in FSW). Astrobee's
// names (ff_names.h) wherever Astrobee has the concept, so the nodelets drop into the flight software unchanged.

namespace rattle {
namespace topics {

constexpr char kGncEkf[] = "gnc/ekf";                         // ff_msgs/EkfState
constexpr char kGncCtlCommand[] = "gnc/ctl/command";          // ff_msgs/FamCommand
constexpr char kLocTruthPose[] = "loc/truth/pose";            // geometry_msgs/PoseStamped
constexpr char kLocTruthTwist[] = "loc/truth/twist";          // geometry_msgs/TwistStamped
constexpr char kLocTruthObstacles[] = "loc/truth/obstacles";  // rattle_msgs/EllipsoidArray (latched): where they are
constexpr char kHwImu[] = "hw/imu";                           // sensor_msgs/Imu
// geometry_msgs/InertiaStamped (latched): FSW's model, the choreographer's; RATTLE's estimate on _est.
constexpr char kMobInertia[] = "mob/inertia";
constexpr char kMobInertiaEst[] = "mob/inertia_est";
constexpr char kGncCtlTraj[] = "gnc/ctl/traj";  // ff_msgs/ControlState: the reference tracked
// The wrench the nozzles applied (post-saturation, body frame, torque about the centre of mass told in
// mob/inertia), from the FSW bridge's inverse FAM: the estimator's input.
constexpr char kAppliedWrench[] = "rattle/applied_wrench";        // geometry_msgs/WrenchStamped
constexpr char kFswHandover[] = "rattle/fsw/handover";            // rattle_msgs/Handover (latched): who flies
constexpr char kForwardInertia[] = "rattle/fsw/forward_inertia";  // std_srvs/Trigger: estimate -> mob/set_inertia
// The simulator's ground truth of the wrench the actuator applied, for checking only (no robot has it).
constexpr char kSimAppliedWrench[] = "sim/applied_wrench";  // geometry_msgs/WrenchStamped
constexpr char kHwPmcCommand[] = "hw/pmc/command";          // ff_hw_msgs/PmcCommand (FAM -> PMCs)
constexpr char kHwPmcState[] = "hw/pmc/state";              // ff_hw_msgs/PmcState (on change, not latched)
constexpr char kHwPmcTelemetry[] = "hw/pmc/telemetry";      // ff_hw_msgs/PmcTelemetry
constexpr char kMobFlightMode[] = "mob/flight_mode";        // ff_msgs/FlightMode (latched, choreographer)
constexpr char kMobSetInertia[] = "mob/set_inertia";        // ff_msgs/SetInertia service (choreographer)
constexpr char kMobSetFlightMode[] =
    "mob/set_flight_mode";                          // rattle_msgs/SetFlightMode service (choreographer stand-in)
constexpr char kGncCtlEnable[] = "gnc/ctl/enable";  // std_srvs/SetBool service (FSW's controller)
// std_msgs/Empty to the controller stand-in: the gnc/control action's STOP goal, in the simulator only.
constexpr char kGncCtlStop[] = "gnc/ctl/stop";
// ff_msgs/MotionState (latched, FSW's choreographer): what FSW's mobility is doing (STOPPING on a STOP).
constexpr char kMobState[] = "mob/state";
// std_srvs/Trigger service of the choreographer stand-in: a STOP motion goal (an operator's stop, or a fault
// response's stopAllMotion), in the simulator only.
constexpr char kMobStop[] = "mob/stop";
constexpr char kHeartbeat[] = "heartbeat";                           // ff_msgs/Heartbeat
constexpr char kParamEst[] = "rattle/param_est";                     // rattle_msgs/ParamEstimate
constexpr char kComEst[] = "rattle/com_est";                         // rattle_msgs/ComEstimate
constexpr char kCalibration[] = "rattle/calibration";                // rattle_msgs/ThrustCalibration
constexpr char kObstacles[] = "rattle/obstacles";                    // rattle_msgs/EllipsoidArray (latched)
constexpr char kGlobalPlan[] = "rattle/global_plan";                 // rattle_msgs/Plan (latched)
constexpr char kGlobalPlanMarkers[] = "rattle/global_plan/markers";  // visualization_msgs/MarkerArray: tree, path
constexpr char kReplanService[] = "rattle/replan";      // std_srvs/Trigger: global replan from the current state
constexpr char kLocalPlan[] = "rattle/local_plan";      // rattle_msgs/Plan
constexpr char kInfoWeights[] = "rattle/info_weights";  // rattle_msgs/InfoWeights
constexpr char kTube[] = "rattle/tube";                 // rattle_msgs/Tube
constexpr char kTubeState[] = "rattle/tube_state";      // rattle_msgs/TubeState (every control tick)
constexpr char kStatus[] = "rattle/status";             // rattle_msgs/Status: the coordinator's phase (latched)
constexpr char kEvents[] = "rattle/events";             // rattle_msgs/Event: the planners' and controller's
constexpr char kDiagnostics[] =
    "/diagnostics";                    // diagnostic_msgs/DiagnosticArray: global, as FSW (ff_names.h TOPIC_DIAGNOSTICS)
constexpr char kSimAck[] = "sim/ack";  // + "/" + component: rattle_msgs/SimAck, latched (deterministic mode)
constexpr char kDeterministicParam[] = "sim_deterministic";  // bool param in the robot's namespace
constexpr char kDeterministicDrainParam[] =
    "sim_deterministic_drain";       // [s wall] (FinalDrain in rattle_ros/deterministic_mode.h)
constexpr char kClock[] = "/clock";  // rosgraph_msgs/Clock (global)

constexpr char kFrameWorld[] = "world";
constexpr char kFrameBody[] = "body";
constexpr char kFrameBodyEst[] = "body_est";

}  // namespace topics
}  // namespace rattle
