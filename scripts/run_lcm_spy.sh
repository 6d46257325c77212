#!/usr/bin/env bash
# lcm-spy with poleguard's message types, so that it decodes every channel. Debian's lcm-spy script
# passes -Xincgc, which Java 17 rejects: JDK_JAVA_OPTIONS tells the JVM to ignore it. lcm-spy finds
# types through CLASSPATH as well as its own class path. Extra arguments go to lcm-spy
# (e.g. --lcm-url). Needs a display (or Xvfb); `scripts/install_deps.sh` installs what it needs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${POLEGUARD_BUILD_DIR:-$root/build}
jar=$build_dir/lcmtypes/poleguard_lcmtypes_java.jar
[ -f "$jar" ] || "$root/scripts/build.sh"
export JDK_JAVA_OPTIONS="-XX:+IgnoreUnrecognizedVMOptions ${JDK_JAVA_OPTIONS:-}"
export CLASSPATH="$jar${CLASSPATH:+:$CLASSPATH}"
exec lcm-spy "$@"
