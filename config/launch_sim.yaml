# poleguard_launch: the stack against the simulator, in real time (run from the project's root).
#   build/launch/poleguard_launch config/launch_sim.yaml [--record]
# The simulator is the robot's side of P2OS, so base_driver is in the loop as on the robot.
log_dir: out/launch                 # <log_dir>/<name>.log
record:                             # lcm-logger (also: --record)
  enabled: false
  file: out/launch/bus.lcmlog
  channels: "SIM_TRUTH|VELOCITY_COMMAND|OBSTACLE_GRID|DEPTH_VALIDITY|BASE_STATE|PROCESS_STATUS|GROUND_PLANE"
restart_delay_s: 1.0                # a crashed process starts again after this long...
max_restarts: 5                     # ...unless it crashed this often...
restart_window_s: 60.0              # ...within this long
hang_timeout_s: 3.0                 # a process silent on PROCESS_STATUS this long is hung: killed, restarted (0: off)
stop_timeout_s: 3.0                 # on Ctrl-C: SIGTERM, then SIGKILL after this long
processes:                          # started in this order, stopped in the reverse
  - name: calibration               # the plane file, from the clear floor at the start pose
    command: [build/simulator/poleguard_simulator, --world, worlds/open_room.yaml, --write-calibration, out/launch/plane.yaml]
    once: true                      # to completion before the rest start
  - name: simulator
    command: [build/simulator/poleguard_simulator, --world, worlds/open_room.yaml, --mode, realtime, --duration-s, "0",
              --p2os-tcp, "127.0.0.1:8101"]
  - name: base_driver
    command: [build/base_driver/poleguard_base_driver, --tcp, "127.0.0.1:8101"]
  - name: detector
    command: [build/detector/poleguard_detector, --plane, out/launch/plane.yaml]
  - name: controller
    command: [build/controller/poleguard_controller, -c, config/controller.yaml]
