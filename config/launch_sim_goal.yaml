# poleguard_launch: the stack against the simulator in real time, the controller in goal mode: it
# drives to GOAL's point (poleguard_send_goal, a planner) around what its local map holds, through
# the same safety layer as guard mode, says how it goes on GOAL_STATUS, and rests without a goal
# (from any folder: the paths below are from root).
#   build/launch/poleguard_launch config/launch_sim_goal.yaml [--record]
#   build/tools/poleguard_send_goal --x 3 --y 1 --wait 60   # in another terminal: the point in the odometry frame
# The simulator is the robot's side of P2OS, so base_driver is in the loop as on the robot. Its DEPTH is
# zstd-compressed, as sensor_driver's, and recorded: poleguard_logplayer replays it into a detector.
root: ..                            # the project's root, from this file's folder: programs, configs, worlds and log_dir are from here
log_dir: out/launch                 # <log_dir>/<name>.log, and launch.log (its own)
record:
  enabled: false
  file: "${log_dir}/bus.lcmlog"    # a new file each start: bus-1.lcmlog, bus-2.lcmlog, ... if it is there
  channels: "DEPTH|SIM_TRUTH|VELOCITY_COMMAND|GOAL|GOAL_STATUS|OBSTACLE_GRID|DEPTH_VALIDITY|BASE_STATE|PROCESS_STATUS|GROUND_PLANE"
restart_delay_s: 1.0
max_restarts: 5
restart_window_s: 60.0
hang_timeout_s: 3.0
stop_timeout_s: 3.0
processes:
  - name: calibration
    command: [build/simulator/poleguard_simulator, --world, worlds/open_room.yaml, --write-calibration, "${log_dir}/plane.yaml"]
    once: true
  - name: simulator
    command: [build/simulator/poleguard_simulator, --world, worlds/open_room.yaml, --mode, realtime, --duration-s, "0", --compress-depth,
              --p2os-tcp, "127.0.0.1:8101"]
  - name: base_driver
    command: [build/base_driver/poleguard_base_driver, --tcp, "127.0.0.1:8101"]
  - name: detector
    command: [build/detector/poleguard_detector, --plane, "${log_dir}/plane.yaml"]
  - name: controller
    command: [build/controller/poleguard_controller, -c, config/controller.yaml, --mode, goal]
