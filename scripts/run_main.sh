#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, runs the paper's scenarios on
# the simulator (Fig. 8 route, Fig. 9 two obstacles, Fig. 7 long run with disturbances,
# a room of 24 obstacles; obstacles are found by detection on the way; the paper's three
# again with the paper's controller alone)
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
/usr/bin/python3 "${repo}/scripts/report.py" "${out}"
if ((${#failed[@]} > 0)); then
  echo "[main] ${#failed[@]} of ${#scenarios[@]} scenarios failed:" >&2
  printf '  %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "[main] all ${#scenarios[@]} scenarios reached their goal; images and metrics in ${out}/<scenario>/"
