# What scripts/demo runs once the workspace is built and sourced: the detector on a built-in
# simulated scenario (the paper's moving robot with one moving obstacle, Hokuyo UTM-30LX at 40 Hz),
# printing what it finds scan by scan; then over the real recordings; and the evaluation of a
# simulated run against the simulator's ground truth. LMO_DEMO_DIR: where its bags go;
# LMO_SHARED: the shared data; LMO_BIN: the folder of process_bag.
set -euo pipefail
out=$LMO_DEMO_DIR
mkdir -p "$out"
data="$LMO_SHARED/data/real"
bin=$LMO_BIN
world=lab_moving_robot_moving_obstacle

echo
echo "== Simulated scenario '$world': 20 s of a Hokuyo UTM-30LX at 40 Hz (every 40th scan shown)"
rosrun laser_moving_obstacles hokuyo_sim --world "$world" --output "$out/simulated.bag" --duration 20 --seed 1
"$bin/process_bag" --input "$out/simulated.bag" --output "$out/detected.bag" --scan-topic /scan --per-scan \
  | awk 'NR % 40 == 1 || /scans\/s/'

echo
echo "== Real recordings, whole (perception, laser odometry, tracking)"
for bag in people_walking_static_robot_leg_tracker_demo urg_moving_sensor_scan_tools_demo \
           two_lasers_obstacle_detector_demo sick_figure8_malaga_with_reference; do
  if [ -f "$data/$bag.bag" ]; then
    printf '%-48s ' "$bag:"
    "$bin/process_bag" --input "$data/$bag.bag" 2>/dev/null
  else
    echo "$bag: not found in $data"
  fi
done

echo
echo "== Evaluation against the simulator's ground truth (a 20 s run of the same scenario)"
rosrun laser_moving_obstacles demo_evaluation --out "$out/evaluation"
