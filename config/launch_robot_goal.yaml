# poleguard_launch: the stack on the robot, the controller in goal mode: it drives to GOAL's point
# (poleguard_send_goal here or on the desk host, a planner) through the same safety layer as guard
# mode, says how it goes on GOAL_STATUS, and rests without a goal (run from the project's root).
#   build/launch/poleguard_launch config/launch_robot_goal.yaml [--record]
#   build/tools/poleguard_send_goal --x 3 --y 1 --wait 60   # here, or on the desk host (README)
# Calibrate first, in a clear room: build/detector/poleguard_calibrate -o config/ground_plane.yaml
log_dir: out/launch
record:
  enabled: false
  file: out/launch/bus.lcmlog
  channels: ".*"
restart_delay_s: 1.0
max_restarts: 5
restart_window_s: 60.0
hang_timeout_s: 3.0
stop_timeout_s: 3.0
processes:
  - name: sensor_driver
    command: [build/sensor_driver/poleguard_sensor_driver, -c, config/sensor_driver.yaml]
  - name: base_driver               # on a serial port; or [--tcp, "host:port"] for MobileSim
    command: [build/base_driver/poleguard_base_driver, -c, config/base_driver.yaml, --serial, /dev/ttyUSB0]
  - name: detector
    command: [build/detector/poleguard_detector, -c, config/detector.yaml, --plane, config/ground_plane.yaml]
  - name: controller
    command: [build/controller/poleguard_controller, -c, config/controller.yaml, --mode, goal]
