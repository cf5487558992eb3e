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
scenarios=(fig8 fig9 fig7 large_room)
failed=()
for i in "${!scenarios[@]}"; do
  scenario="${scenarios[$i]}"
  left=$((${#scenarios[@]} - i - 1))
  echo "[main] scenario $((i + 1)) of ${#scenarios[@]} (${left} left after it): ${scenario}:" \
    "rosrun nav_sim run_scenario --world nav_world/worlds/${scenario}.yaml --out ${out}/${scenario}"
  # stdout: metrics.json; stderr (progress, and why a run failed) to the terminal.
  if ! rosrun nav_sim run_scenario --world "${repo}/nav_world/worlds/${scenario}.yaml" \
       --out "${out}/${scenario}" > "${out}/${scenario}.json"; then
    reason="$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["reason"])' \
      "${out}/${scenario}/status.json" 2>/dev/null || echo "no status written")"
    echo "[main] ${scenario} FAILED: ${reason} (log: ${out}/${scenario}/roslaunch.log)" >&2
    failed+=("${scenario}: ${reason}")
  fi
done
/usr/bin/python3 "${repo}/scripts/report.py" "${out}"
if ((${#failed[@]} > 0)); then
  echo "[main] ${#failed[@]} of ${#scenarios[@]} scenarios failed:" >&2
  printf '  %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "[main] all ${#scenarios[@]} scenarios reached their goal; images and metrics in ${out}/<scenario>/"
