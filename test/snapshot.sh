#!/usr/bin/env bash
# Runs the demo (planner + RViz) under Xvfb and saves an RViz screenshot mid-playback to
# build_ws/snapshot.png (or $SNAPSHOT_OUT). Needs the workspace sourced (make snapshot does it).
# Env: SNAPSHOT_WAIT seconds to wait after the first object is picked up (default 1.0),
#      SNAPSHOT_TIMEOUT seconds to wait for a plan at most (default 240).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${SNAPSHOT_OUT:-$here/build_ws/snapshot.png}"
mkdir -p "$(dirname "$out")"
wait_after="${SNAPSHOT_WAIT:-1.0}"
timeout_plan="${SNAPSHOT_TIMEOUT:-240}"
export ROS_MASTER_URI="http://localhost:${SNAPSHOT_PORT:-11391}"
export ROS_HOME="${ROS_HOME:-$HOME/.ros}"

inner=$(mktemp)
cat > "$inner" <<INNER
set -u
roslaunch -p ${ROS_MASTER_URI##*:} "$here/launch_files/demo.launch" $* > "$out.log" 2>&1 &
launch=\$!
trap 'kill -INT \$launch 2>/dev/null; wait \$launch 2>/dev/null' EXIT
# Wait until the node reports that playback started (or the scene is up, when no planner).
for i in \$(seq 1 \$((2 * $timeout_plan))); do
  sleep 0.5
  if grep -q "carrying object" "$out.log" 2>/dev/null; then break; fi
  if grep -q "plan failed\|could not be built\|planner_node-[0-9]*\] process has died" "$out.log" 2>/dev/null; then break; fi
  # A node without planning services: the scene is all there is to show.
  if grep -q "ready in" "$out.log" && ! grep -q "loading the planner" "$out.log" && [ \$i -gt 5 ]; then break; fi
done
sleep $wait_after
import -window root "$out"
echo "saved $out"
INNER
xvfb-run -a -s "-screen 0 1024x768x24" bash "$inner"
rm -f "$inner"
