#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, runs the paper's scenarios on
# the simulator (Fig. 8 route, Fig. 9 two obstacles, Fig. 7 long run with disturbances,
# a room of 24 obstacles; obstacles are found by detection on the way; the paper's three
# again with the paper's controller alone)
# through the real nodelets; then the robot's own configuration (nav_bringup/robot.launch,
# unchanged) on closed-loop device emulators in real time (Fig. 8, Fig. 9 in both NAV200
# modes; each in a private network namespace, for its LCM multicast); and prints a table
# beside the paper's numbers.
# Results: out/<scenario>/{metrics.json, occupancy.png, path.png, localization_error.png}.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${OUT_DIR:-${repo}/out}"
"${repo}/scripts/install_deps.sh"
"${repo}/scripts/build.sh"

export PATH="/usr/bin:/bin:${PATH}"
set +u
# shellcheck disable=SC1091
source "${repo}/build/devel/setup.bash"
set -u
mkdir -p "${out}"
# name:world:controller. The default controller (track) on every scenario; the paper's
# controller alone (Fig. 5) on the paper's three, for the comparison (issue 18).
scenarios=(fig8:fig8:track fig9:fig9:track fig7:fig7:track large_room:large_room:track
  fig8_paper:fig8:paper fig9_paper:fig9:paper fig7_paper:fig7:paper)
failed=()
for i in "${!scenarios[@]}"; do
  IFS=: read -r scenario world controller <<< "${scenarios[$i]}"
  left=$((${#scenarios[@]} - i - 1))
  echo "[main] scenario $((i + 1)) of ${#scenarios[@]} (${left} left after it): ${scenario}:" \
    "rosrun nav_sim run_scenario --world nav_world/worlds/${world}.yaml" \
    "--controller ${controller} --out ${out}/${scenario}"
  # stdout: metrics.json; stderr (progress, and why a run failed) to the terminal.
  if ! rosrun nav_sim run_scenario --world "${repo}/nav_world/worlds/${world}.yaml" \
       --controller "${controller}" --out "${out}/${scenario}" > "${out}/${scenario}.json"; then
    reason="$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["reason"])' \
      "${out}/${scenario}/status.json" 2>/dev/null || echo "no status written")"
    echo "[main] ${scenario} FAILED: ${reason} (log: ${out}/${scenario}/roslaunch.log)" >&2
    failed+=("${scenario}: ${reason}")
  fi
done

# The robot's own configuration on closed-loop emulators (nav_hil/robot_emulated_scenario.launch):
# name:world:NAV200 protocol. Real time, each in a network namespace of its own: as root
# `unshare -n`, otherwise a user namespace with it (`unshare -rn`).
robot_scenarios=(robot_fig8:fig8:nav200 robot_fig9:fig9:nav200
  robot_fig9_landmark:fig9:nav350_landmark)
netns=(unshare -n)
[[ "$(id -u)" -eq 0 ]] || netns=(unshare -rn)
if ! "${netns[@]}" true 2>/dev/null; then
  echo "[main] skipping the robot.launch runs: '${netns[*]}' is not allowed here (run as root)" >&2
  robot_scenarios=()
fi
netns_up='ip link set lo up && ip route add 224.0.0.0/4 dev lo && exec "$@"'
for i in "${!robot_scenarios[@]}"; do
  IFS=: read -r scenario world protocol <<< "${robot_scenarios[$i]}"
  echo "[main] robot.launch on emulators $((i + 1)) of ${#robot_scenarios[@]}: ${scenario}:" \
    "${netns[*]} ... rosrun nav_sim run_scenario --world nav_world/worlds/${world}.yaml" \
    "--launch nav_hil/robot_emulated_scenario.launch --arg nav200_protocol:=${protocol}" \
    "--out ${out}/${scenario} (real time)"
  if ! "${netns[@]}" bash -c "${netns_up}" netns rosrun nav_sim run_scenario \
       --world "${repo}/nav_world/worlds/${world}.yaml" --timeout 60 --out "${out}/${scenario}" \
       --launch nav_hil/robot_emulated_scenario.launch --arg "nav200_protocol:=${protocol}" \
       > "${out}/${scenario}.json"; then
    reason="$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["reason"])' \
      "${out}/${scenario}/status.json" 2>/dev/null || echo "no status written")"
    echo "[main] ${scenario} FAILED: ${reason} (log: ${out}/${scenario}/roslaunch.log)" >&2
    failed+=("${scenario}: ${reason}")
  fi
done
/usr/bin/python3 "${repo}/scripts/report.py" "${out}"
if ((${#failed[@]} > 0)); then
  echo "[main] ${#failed[@]} of $((${#scenarios[@]} + ${#robot_scenarios[@]})) scenarios failed:" >&2
  printf '  %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "[main] all $((${#scenarios[@]} + ${#robot_scenarios[@]})) scenarios reached their goal; images and metrics in ${out}/<scenario>/"
