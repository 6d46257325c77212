# poleguard_launch: the stack on the robot, the controller in guard mode: it follows VELOCITY_REQUEST
# (poleguard_teleop on the robot or on the desk host, a planner) through its safety layer, and holds
# the robot at rest while nobody asks (from any folder: the paths below are from root).
#   build/launch/poleguard_launch config/launch_robot_guard.yaml [--record]
#   build/teleop/poleguard_teleop [--joystick /dev/input/js0]     # here, or on the desk host (README)
# Calibrate first, in a clear room: build/detector/poleguard_calibrate -o config/ground_plane.yaml
root: ..                            # the project's root, from this file's folder: programs, configs, worlds and log_dir are from here
log_dir: out/launch                 # <log_dir>/<name>.log, and launch.log (its own)
record:
  enabled: false
  file: "${log_dir}/bus.lcmlog"    # a new file each start: bus-1.lcmlog, bus-2.lcmlog, ... if it is there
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
    command: [build/controller/poleguard_controller, -c, config/controller.yaml, --mode, guard]
