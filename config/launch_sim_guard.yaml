# poleguard_launch: the stack against the simulator in real time, the controller in guard mode: it
# follows VELOCITY_REQUEST (poleguard_teleop, a planner, a script) through its safety layer, and
# holds the robot at rest while nobody asks (run from the project's root).
#   build/launch/poleguard_launch config/launch_sim_guard.yaml [--record]
#   build/teleop/poleguard_teleop                     # in another terminal: w a s d, space stops, q quits
# The simulator is the robot's side of P2OS, so base_driver is in the loop as on the robot.
log_dir: out/launch
record:
  enabled: false
  file: out/launch/bus.lcmlog
  channels: "SIM_TRUTH|VELOCITY_COMMAND|VELOCITY_REQUEST|OBSTACLE_GRID|DEPTH_VALIDITY|BASE_STATE|PROCESS_STATUS|GROUND_PLANE"
restart_delay_s: 1.0
max_restarts: 5
restart_window_s: 60.0
hang_timeout_s: 3.0
stop_timeout_s: 3.0
processes:
  - name: calibration
    command: [build/simulator/poleguard_simulator, --world, worlds/open_room.yaml, --write-calibration, out/launch/plane.yaml]
    once: true
  - name: simulator
    command: [build/simulator/poleguard_simulator, --world, worlds/open_room.yaml, --mode, realtime, --duration-s, "0",
              --p2os-tcp, "127.0.0.1:8101"]
  - name: base_driver
    command: [build/base_driver/poleguard_base_driver, --tcp, "127.0.0.1:8101"]
  - name: detector
    command: [build/detector/poleguard_detector, --plane, out/launch/plane.yaml]
  - name: controller
    command: [build/controller/poleguard_controller, -c, config/controller.yaml, --mode, guard]
