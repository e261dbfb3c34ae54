#!/usr/bin/env bash
# Robot B in rviz (launch/view_robot.launch): sets up the workspace like the README commands,
# installs Debian's rviz the first time (it is large, and the tests do not need it), and starts
# the view. Arguments go to roslaunch:
#   ./scripts/view_robot.sh replay:=true mode:=rri set:=letters   robot B repeats the demo
#   ./scripts/view_robot.sh rviz:=false                            headless: tf only
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
sign_hand_setup
want_rviz=1
for arg in "$@"; do
  [ "$arg" = "rviz:=false" ] && want_rviz=0
done
# Under /opt/ros, rosdep installed rviz with the package's other dependencies (package.xml).
if [ "$want_rviz" -eq 1 ] && ! command -v rviz > /dev/null && [ -z "$(sign_hand_opt_ros)" ]; then
  SIGN_HAND_DEBS=(rviz)
  sign_hand_install_debs
fi
exec roslaunch sign_hand view_robot.launch "$@"
