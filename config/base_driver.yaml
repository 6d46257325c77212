# poleguard_base_driver. Every key is optional; these are the defaults.
serial_port: ""              # e.g. /dev/ttyUSB0; "" connects over TCP instead
baud: 9600                   # 9600 on older controllers, 115200 on ARCOS
tcp_host: 127.0.0.1          # MobileSim or poleguard_emulated_pioneer
tcp_port: 8101
max_linear_mps: 0.8          # commands are clamped to these, and to the robot's own top speeds
max_angular_radps: 5.2359    # 300 deg/s, the P3-AT's absolute cap (the paper's 5.6 rad/s is clamped here)
command_timeout_s: 0.2       # no VELOCITY_COMMAND for this long: stop (at most 0.25)
keepalive_s: 0.5             # a command or PULSE at least this often
handshake_retry_s: 1.0
sip_timeout_s: 2.0           # no SIP for this long: the link is lost, reconnect
lcm_url: ""
key_file: ""                 # the bus key; "" = $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key (poleguard_keygen)
auth_window_s: 1.0           # a command signed longer ago than this is refused
clock_skew_s: 0.1            # how far another host's clock may run ahead (two hosts: measure it, e.g. chronyc tracking)
state_period_s: 0.1          # BASE_STATE at least this often, with the link state while the robot is not connected
robots:                      # conversion factors for subclasses not built in (p3at and p3at-sh are)
  p3dx:                      # facts from the robot's parameter file
    angle_conv_rad: 0.001534
    dist_conv_mm: 0.485
    vel_conv: 1.0
    range_conv: 1.0
    diff_conv: 0.0056
    vel2_divisor: 20
