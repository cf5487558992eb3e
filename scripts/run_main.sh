#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, runs the paper's scenarios on
# the simulator (Fig. 8 route, Fig. 9 two obstacles, Fig. 7 long run with disturbances,
# a room of 24 obstacles; obstacles are found by detection on the way)
# through the real nodelets, and prints a table beside the paper's numbers.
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
status=0
for scenario in fig8 fig9 fig7 large_room; do
  echo "[main] ${scenario}: rosrun nav_sim run_scenario --world nav_world/worlds/${scenario}.yaml --out ${out}/${scenario}"
  if ! rosrun nav_sim run_scenario --world "${repo}/nav_world/worlds/${scenario}.yaml" --out "${out}/${scenario}" \
       > "${out}/${scenario}.json"; then
    echo "[main] ${scenario} failed: see ${out}/${scenario}/roslaunch.log" >&2
    status=1
  fi
done
/usr/bin/python3 "${repo}/scripts/report.py" "${out}"
exit "${status}"
