# poleguard_launch: the stack against the simulator in real time, the controller in goal mode: it
# drives to GOAL's point (poleguard_send_goal, a planner) around what its local map holds, through
# the same safety layer as guard mode, says how it goes on GOAL_STATUS, and rests without a goal
# (run from the project's root).
#   build/launch/poleguard_launch config/launch_sim_goal.yaml [--record]
#   build/tools/poleguard_send_goal --x 3 --y 1 --wait 60   # in another terminal: the point in the odometry frame
# The simulator is the robot's side of P2OS, so base_driver is in the loop as on the robot.
log_dir: out/launch
record:
  enabled: false
  file: out/launch/bus.lcmlog
  channels: "SIM_TRUTH|VELOCITY_COMMAND|GOAL|GOAL_STATUS|OBSTACLE_GRID|DEPTH_VALIDITY|BASE_STATE|PROCESS_STATUS|GROUND_PLANE"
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
    command: [build/controller/poleguard_controller, -c, config/controller.yaml, --mode, goal]
