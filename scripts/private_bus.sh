# Sourced by scripts and tests that run processes on LCM: re-executes the caller inside a private
# network namespace whose loopback carries multicast, so that no LCM traffic leaves this machine's
# sandbox. Usage, at the top of a bash script:  source "$(dirname "$0")/.../private_bus.sh" "$@"
if [ "${POLEGUARD_PRIVATE_BUS:-}" != 1 ]; then
  export POLEGUARD_PRIVATE_BUS=1
  if [ "$(id -u)" -eq 0 ]; then
    exec unshare --net -- "$0" "$@"
  else
    exec unshare --map-root-user --net -- "$0" "$@"
  fi
fi
ip link set lo up
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo
# Large frames need a large receive buffer; the kernel caps it at net.core.rmem_max.
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608"
# new_bus_key KEYGEN DIR: a fresh bus key for this private bus in DIR/bus.key, used by every process
# started after (POLEGUARD_KEY_FILE): commands and planes on the bus are signed with it.
new_bus_key() {
  "$1" --output "$2/bus.key" > /dev/null
  export POLEGUARD_KEY_FILE="$2/bus.key"
}
