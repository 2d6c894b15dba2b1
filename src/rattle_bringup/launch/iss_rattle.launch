<launch>
  <!-- The whole RATTLE stack on an ISS scenario, flying through FSW's interfaces: the simulator with FSW's
       FAM, PMCs, controller and choreographer; the FSW bridge (inverse FAM, hand-over, inertia relay);
       RATTLE's estimator and tube MPC (LLP-like manager) and planners and coordinator (MLP-like manager).
       roslaunch launch/iss_rattle.launch [scenario:=...] [info_aware:=false] [real_time_factor:=5]
                 [rviz:=true] [record:=true bag:=/abs/run.bag] [ns:=queen]
       Machines: RATTLE's LLP-like manager runs on llp_address, the MLP-like one on mlp_address (both this
       host by default); llp_env / mlp_env name env-loader scripts for the remote side. -->
  <arg name="scenario" default="$(dirname)/../scenarios/iss_default.yaml"/>
  <arg name="ns" default=""/>
  <arg name="info_aware" default="true"/>
  <arg name="real_time_factor" default="0"/>   <!-- > 0 overrides the scenario's -->
  <arg name="seed" default="-1"/>              <!-- >= 0 overrides the scenario's -->
  <arg name="stop_time" default="0"/>          <!-- > 0: stop the sim (and ROS) at this sim time [s] -->
  <arg name="shutdown_when_finished" default="false"/>  <!-- stop everything 3 s after DONE or FAULT -->
  <arg name="start_delay" default="2"/>        <!-- wall seconds for recorders to connect -->
  <arg name="lockstep" default="$(eval float(arg('real_time_factor')) > 1.0)"/>  <!-- faster than real time: wait for the controller -->
  <!-- deterministic: sim time stands still until every component has answered each gnc/ekf (sim/ack), plans
       are charged their lead as latency and solvers stop on iteration limits: the same seed gives the same
       run on any machine at any load. unpaced (with deterministic): as fast as the components answer. -->
  <arg name="deterministic" default="false"/>
  <arg name="unpaced" default="false"/>
  <!-- one_process: RATTLE's LLP- and MLP-like nodelets in the simulator's manager too (messages between them
       intraprocess, no TCP): for fast campaigns; the robot's layout keeps them apart. -->
  <arg name="one_process" default="false"/>
  <arg name="rviz" default="false"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(env PWD)/run.bag"/>
  <!-- fsw:=false only for algorithm tests on the ideal actuator: no FAM, FSW controller, choreographer or
       bridge; RATTLE commands the body wrench directly and reads the simulator's ground-truth wrench. -->
  <arg name="fsw" default="true"/>
  <arg name="sim_manager" default="sim_manager"/>  <!-- the simulator and FSW's stand-ins (FAM, controller, choreographer) -->
  <!-- A deterministic run in one process records from inside that manager (rattle_bringup/Recorder): the
       messages reach the recorder intraprocess, a quarter less wall time than a recorder process. -->
  <arg name="sim_manager_path" value="$(eval '/' + (arg('ns') + '/' if arg('ns') else '') + arg('sim_manager'))"/>
  <arg name="record_in_manager" value="$(eval arg('record') and arg('one_process') and arg('deterministic'))"/>
  <!-- What a run records, "TOPIC TYPE" where the publisher is a shared pointer's: the recorder in the manager
       takes those as their type (no serialisation for it), a recorder process as bytes (bag_recorder.h) -->
  <arg name="record_topics" value="[/clock rosgraph_msgs/Clock, /tf, /diagnostics,
                                     $(arg ns)/gnc/ekf ff_msgs/EkfState, $(arg ns)/gnc/ctl/command ff_msgs/FamCommand,
                                     $(arg ns)/loc/truth/pose geometry_msgs/PoseStamped,
                                     $(arg ns)/loc/truth/twist geometry_msgs/TwistStamped, $(arg ns)/hw/imu sensor_msgs/Imu,
                                     $(arg ns)/sim/applied_wrench geometry_msgs/WrenchStamped,
                                     $(arg ns)/hw/pmc/command ff_hw_msgs/PmcCommand, $(arg ns)/hw/pmc/state ff_hw_msgs/PmcState,
                                     $(arg ns)/hw/pmc/telemetry ff_hw_msgs/PmcTelemetry, $(arg ns)/mob/flight_mode ff_msgs/FlightMode,
                                     $(arg ns)/rattle/obstacles rattle_msgs/EllipsoidArray, $(arg ns)/loc/truth/obstacles rattle_msgs/EllipsoidArray, $(arg ns)/rattle/param_est rattle_msgs/ParamEstimate, $(arg ns)/rattle/com_est rattle_msgs/ComEstimate, $(arg ns)/rattle/calibration rattle_msgs/ThrustCalibration,
                                     $(arg ns)/mob/inertia geometry_msgs/InertiaStamped, $(arg ns)/mob/inertia_est geometry_msgs/InertiaStamped,
                                     $(arg ns)/rattle/global_plan rattle_msgs/Plan, $(arg ns)/rattle/local_plan rattle_msgs/Plan, $(arg ns)/rattle/info_weights rattle_msgs/InfoWeights,
                                     $(arg ns)/rattle/tube rattle_msgs/Tube, $(arg ns)/rattle/tube_state rattle_msgs/TubeState,
                                     $(arg ns)/rattle/status rattle_msgs/Status, $(arg ns)/rattle/events rattle_msgs/Event, $(arg ns)/rattle/global_plan/markers visualization_msgs/MarkerArray,
                                     $(arg ns)/rattle/applied_wrench geometry_msgs/WrenchStamped,
                                     $(arg ns)/rattle/fsw/handover rattle_msgs/Handover, $(arg ns)/gnc/ctl/traj ff_msgs/ControlState, $(arg ns)/heartbeat]"/>
  <arg name="mlp" default="true"/>               <!-- false: RATTLE's MLP-like half runs elsewhere (another host) -->
  <arg name="llp_address" default="localhost"/>
  <arg name="mlp_address" default="localhost"/>
  <arg name="llp_env" default="/opt/astrobee/env_wrapper.sh"/>  <!-- env-loaders of a remote half (FSW's) -->
  <arg name="mlp_env" default="/opt/astrobee/env_wrapper.sh"/>
  <!-- rattle faults: a fault agent (rattle_fault_agent) with this configuration injects one fault from
       outside the nodes and ends the run once the outcome is settled; RATTLE then reads gnc/ekf from
       ekf_topic (the agent's relay) when the fault is on gnc/ekf. -->
  <arg name="fault_config" default=""/>
  <arg name="ekf_topic" default="gnc/ekf"/>
  <arg name="obstacles_topic" default="rattle/obstacles"/>
  <arg name="pmc_command_topic" default="hw/pmc/command"/>  <!-- where the simulated PMCs listen -->
  <arg name="shutdown_delay" default="3"/>
  <!-- What loads each nodelet: rattle_bringup's load_nodelet exits once its nodelet is in the manager. nodelet's
       own client stays up for the run as a node on sim time, and at many times real time the 13 of them, each
       receiving /clock, took a sixth of a run's CPU. loader_pkg:=nodelet loader_type:=nodelet for nodelet's. -->
  <arg name="loader_pkg" default="rattle_bringup"/>
  <arg name="loader_type" default="load_nodelet"/>

  <!-- The ISS and the FSW below RATTLE: the simulator with FSW's FAM, PMCs, controller (holding the robot
       until the hand-over) and choreographer (flight mode "off" at first, as on the ISS). -->
  <include file="$(find astrobee_sim_lite)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="manager" value="$(arg sim_manager)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="stop_time" value="$(arg stop_time)"/>
    <arg name="start_delay" value="$(arg start_delay)"/>
    <!-- gnc/ekf: FSW's controller (in the sim's manager), RATTLE's two managers, the recorder; each process once -->
    <arg name="wait_for_subscribers" value="$(eval (1 if arg('fsw') or arg('one_process') else 0) + (0 if arg('one_process') else (2 if arg('ekf_topic') == 'gnc/ekf' else 1)) + (1 if arg('record') and not arg('record_in_manager') else 0))"/>
    <arg name="wait_for_truth_subscribers" value="$(eval (1 if arg('record') and not arg('record_in_manager') else 0) + (0 if arg('fsw') else 1))"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="deterministic" value="$(arg deterministic)"/>
    <!-- the end's drain: everything in one manager with its recorder, messages are delivered on publication -->
    <arg name="deterministic_drain" value="$(eval 0.25 if arg('one_process') and (arg('record_in_manager') or not arg('record')) else 1.0)"/>
    <arg name="unpaced" value="$(arg unpaced)"/>
    <!-- who answers: FSW's controller and the bridge's hand-over (when flying through FSW), and RATTLE -->
    <arg name="deterministic_components" value="$(eval ('[ctl, handover, ' if arg('fsw') else '[') + 'estimator, control' + (', global_planner, local_planner, coordinator' if arg('mlp') else '') + ']')"/>
    <!-- through FSW: the nozzles' wrench (the bridge's inverse FAM), then the estimator's use of it -->
    <arg name="deterministic_chain" value="$(eval '[inverse_fam, estimator_wrench]' if arg('fsw') else '[]')"/>
    <arg name="deterministic_ready_only" value="$(eval '[record]' if arg('record_in_manager') else '[]')"/>
    <arg name="viz" value="$(arg rviz)"/>
    <arg name="rviz" value="false"/>
    <arg name="fsw" value="$(arg fsw)"/>
    <arg name="pmc_command_topic" value="$(arg pmc_command_topic)"/>
    <arg name="loader_pkg" value="$(arg loader_pkg)"/>
    <arg name="loader_type" value="$(arg loader_type)"/>
  </include>

  <!-- The FSW bridge in the simulator's (FSW's) manager, so its watchdog outlives RATTLE's managers; then
       RATTLE itself exactly as on the robot (rattle_fsw.launch), its LLP- and MLP-like managers apart. In
       the simulator the bridge asks the choreographer stand-in for the flight mode. -->
  <include if="$(arg fsw)" file="$(find rattle_fsw_bridge)/launch/bridge.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="manager" value="$(arg sim_manager)"/>
    <arg name="set_flight_mode" value="true"/>
    <arg name="scenario" value="$(arg scenario)"/>  <!-- the inverse FAM's nozzle trims: the scenario's robot -->
    <arg name="loader_pkg" value="$(arg loader_pkg)"/>
    <arg name="loader_type" value="$(arg loader_type)"/>
  </include>
  <include file="$(dirname)/rattle_fsw.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="info_aware" value="$(arg info_aware)"/>
    <arg name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
    <arg name="bridge" value="false"/>
    <arg name="mlp" value="$(arg mlp)"/>
    <arg name="wait_for_handover" value="$(arg fsw)"/>
    <arg name="applied_wrench" value="$(eval 'rattle/applied_wrench' if arg('fsw') else 'sim/applied_wrench')"/>
    <arg name="mlp_required" value="$(eval arg('shutdown_when_finished') and arg('fault_config') == '')"/>  <!-- the coordinator's shutdown ends the run -->
    <arg name="ekf_topic" value="$(arg ekf_topic)"/>
    <arg name="obstacles_topic" value="$(arg obstacles_topic)"/>
    <arg name="shutdown_delay" value="$(arg shutdown_delay)"/>
    <arg name="llp_address" value="$(arg llp_address)"/>
    <arg name="mlp_address" value="$(arg mlp_address)"/>
    <arg name="llp_env" value="$(arg llp_env)"/>
    <arg name="mlp_env" value="$(arg mlp_env)"/>
    <arg if="$(arg one_process)" name="llp_manager" value="$(arg sim_manager)"/>
    <arg if="$(arg one_process)" name="mlp_manager" value="$(arg sim_manager)"/>
    <arg if="$(arg one_process)" name="start_llp_manager" value="false"/>
    <arg if="$(arg one_process)" name="start_mlp_manager" value="false"/>
    <arg name="loader_pkg" value="$(arg loader_pkg)"/>
    <arg name="loader_type" value="$(arg loader_type)"/>
  </include>

  <group unless="$(eval arg('fault_config') == '')" ns="/$(arg ns)">
    <node pkg="rattle_tools" type="rattle_fault_agent" name="fault_agent" output="screen" required="true">
      <rosparam command="load" file="$(arg fault_config)"/>
    </node>
  </group>

  <!-- The operator's view: obstacles, robot, truth path (sim Viz), RRT tree and path (global planner),
       every global plan, the local plan, the tube and the goal (rattle_viz). -->
  <group if="$(arg rviz)" ns="/$(arg ns)">
    <node pkg="rattle_tools" type="rattle_viz" name="rattle_viz" output="screen">
      <param name="scenario" value="$(arg scenario)"/>
    </node>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find rattle_bringup)/rviz/rattle.rviz"/>

  <!-- rattle_record, not rosbag record: rosbag's 100-message subscriber queues drop messages when
       the machine is loaded at real_time_factor > 1, and a lossy bag does not replay to the same
       estimate. Writes bag.active, renamed to bag when it closes. -->
  <node if="$(eval arg('record') and not arg('record_in_manager'))" pkg="rattle_bringup" type="rattle_record"
        name="record" output="log">
    <param name="bag" value="$(arg bag)"/>
    <rosparam param="topics" subst_value="true">$(arg record_topics)</rosparam>
  </node>
  <node if="$(arg record_in_manager)" pkg="$(arg loader_pkg)" type="$(arg loader_type)" name="record" output="log"
        args="load rattle_bringup/Recorder $(arg sim_manager_path) --no-bond">
    <param name="bag" value="$(arg bag)"/>
    <param name="robot_ns" value="/$(arg ns)"/>
    <rosparam param="topics" subst_value="true">$(arg record_topics)</rosparam>
  </node>
</launch>
