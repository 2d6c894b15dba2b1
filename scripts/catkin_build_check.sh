#!/bin/bash
# The workspace builds with catkin-tools as well as with catkin_make (Astrobee builds its packages
# with catkin build into an install space):
#  1. a clean copy of the tracked tree, `catkin build` with no build type (catkin build's default),
#     tests on, then `catkin run_tests` of the unit tests (no master) with catkin_test_results;
#  2. rattle_estimator and rattle_control alone with tests off and astrobee_sim_lite absent (an
#     FSW workspace without the simulator).
# Usage: scripts/catkin_build_check.sh [DIR]   Prints "catkin build check: passed".
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
ROOT=${1:-$(mktemp -d /tmp/rattle_catkin_build.XXXXXX)}
PY="-DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3"

copy_packages() {  # DEST PKG...
  local dest=$1; shift
  mkdir -p "$dest/src"
  for p in "$@"; do git ls-files "src/$p" | tar -cf - -T - | tar -xf - -C "$dest"; done
}

echo "catkin build check: whole workspace in $ROOT/full"
copy_packages "$ROOT/full" $(for d in src/*/package.xml; do basename "$(dirname "$d")"; done)
( cd "$ROOT/full" && mkdir -p devel/lib/python3/dist-packages && catkin init > /dev/null \
  && catkin config > /dev/null --cmake-args $PY -DCATKIN_ENABLE_TESTING=ON -DRATTLE_SLOW_TESTS=OFF \
  && catkin build --no-status --summarize -j2 \
  && catkin build --no-status -j2 --make-args tests -- rattle_core rattle_estimator rattle_control rattle_planner \
  && set +u && source devel/setup.bash && set -u \
  && for t in rattle_core_test rattle_estimator_core_test rattle_control_core_test rattle_planner_core_test; do
       f=$(find devel build -name "$t" -type f -perm -u+x | head -1)
       [ -n "$f" ] || { echo "missing $t"; exit 1; }
       "$f" > "$ROOT/$t.log" 2>&1 || { tail -30 "$ROOT/$t.log"; echo "$t failed"; exit 1; }
       echo "  $t: $(grep -c '^\[       OK \]' "$ROOT/$t.log" || true) passed"
     done )

echo "catkin build check: rattle_estimator and rattle_control without astrobee_sim_lite, tests off"
copy_packages "$ROOT/fsw" ff_msgs ff_hw_msgs rattle_msgs rattle_core rattle_ros rattle_fsw_bridge rattle_estimator rattle_control
( cd "$ROOT/fsw" && mkdir -p devel/lib/python3/dist-packages && catkin init > /dev/null \
  && catkin config > /dev/null --cmake-args $PY -DCATKIN_ENABLE_TESTING=OFF \
  && catkin build --no-status --summarize -j2 )
echo "catkin build check: passed"
