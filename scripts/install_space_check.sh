#!/bin/bash
# Builds the install space (what Astrobee deploys to the robot) and runs `rattle run` from it alone:
# the source and devel trees are moved away for the run (and moved back on exit, whatever happens),
# the install tree is copied to a temporary prefix, and the environment is only its setup.bash.
# Usage: scripts/install_space_check.sh [SCENARIO]   (default iss_default). Prints "install check: passed".
set -euo pipefail
cd "$(dirname "$0")/.."
WS=$PWD
SCENARIO=${1:-iss_default}
make install
PREFIX=$(mktemp -d /tmp/rattle_install.XXXXXX)
OUT=$(mktemp -d /tmp/rattle_install_run.XXXXXX)
cp -a install/. "$PREFIX/"
restore() {
  [ -d "$WS/src.away" ] && mv "$WS/src.away" "$WS/src"
  [ -d "$WS/devel.away" ] && mv "$WS/devel.away" "$WS/devel"
  [ -d "$WS/build.away" ] && mv "$WS/build.away" "$WS/build"
  return 0
}
trap restore EXIT
mv src src.away
mv devel devel.away
mv build build.away
rc=0
( cd "$OUT" && env -i HOME="$OUT" PATH=/usr/bin:/bin ROS_HOME="$OUT/ros" ROS_IP=127.0.0.1 \
    ROSCONSOLE_STDOUT_LINE_BUFFERED=1 bash -c \
    "source '$PREFIX/setup.bash' && echo \"ROS_PACKAGE_PATH=\$ROS_PACKAGE_PATH\" && \
     rattle run $SCENARIO --out '$OUT/run' --rtf 5" ) || rc=$?
restore
if [ "$rc" -eq 0 ] && grep -q '"reached_goal": true' "$OUT/run/summary.json"; then
  echo "install check: passed ($OUT/run/summary.json, from $PREFIX)"
else
  echo "install check: FAILED (rattle run exit $rc)" >&2
  exit 1
fi
