#!/usr/bin/env bash
# Soak gate: the whole stack on the simulator for MINUTES of wall time (default 60),
# driving laps of nav_world/worlds/soak.yaml (two obstacles found by detection) with one
# Fig. 7 disturbance a lap (a 0.5 s NAV200 offset of 0.3 m, then a 0.3 m / 10 deg pose
# jump, in turn; set off half way along the first leg). Fails on: any process dying, a lap that
# does not end at its goal, a localization error over 2 cm outside the 2 s after a
# disturbance, resident memory of any process growing over 10 % after the warm-up (the
# first 5 minutes), open files or threads of any process growing.
#
#   scripts/soak.sh [MINUTES]        results in out/soak/: metrics.json (the summary),
#                                    soak.png (memory per process, localization error)
#   SOAK_RTF=F scripts/soak.sh       pace the simulator at F x real time (default 0: as
#                                    fast as the stack keeps up)
# Installs what is missing and builds first, like the main job.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
minutes="${1:-60}"
rtf="${SOAK_RTF:-0}"
out="${OUT_DIR:-${repo}/out}/soak"
[[ "${minutes}" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "soak.sh: MINUTES must be a number, got '${minutes}'" >&2; exit 2; }
"${repo}/scripts/install_deps.sh"
"${repo}/scripts/build.sh"

export PATH="/usr/bin:/bin:${PATH}"
set +u
# shellcheck disable=SC1091
source "${repo}/build/devel/setup.bash"
set -u
mkdir -p "${out}"
world="${repo}/nav_world/worlds/soak.yaml"
echo "[soak] ${minutes} min of laps of nav_world/worlds/soak.yaml (real-time factor ${rtf:-max}); results in ${out}"
status=0
rosrun nav_sim run_scenario --world "${world}" --out "${out}" --launch nav_sim/soak.launch \
  --real-time-factor "${rtf}" --arg "minutes:=${minutes}" --progress-period 30 \
  --wall-timeout "$(/usr/bin/python3 -c "print(${minutes} * 60 + 900)")" > "${out}/summary.json" || status=$?
if [[ -f "${out}/metrics.json" ]]; then
  /usr/bin/python3 - "${out}/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
print('[soak] %s: %d laps in %.1f min wall, %.0f s sim (%.1fx), %d disturbances' % (
    'PASSED' if m['reached'] else 'FAILED', m['laps'], m['wall_s'] / 60, m['sim_s'], m['real_time_factor'],
    m['disturbances']))
print('[soak] localization: RMS %.2f mm, max %.2f mm outside the 2 s after a disturbance' % (
    m['loc_rms_m'] * 1000, m['loc_max_outside_settle_m'] * 1000))
print('[soak] %-24s %10s %10s %8s %9s %9s' % ('process', 'RSS@warmup', 'RSS end', 'growth', 'threads', 'fds'))
for p in m['processes']:
    print('[soak] %-24s %8.1f MB %8.1f MB %7.1f%% %4d->%-4d %4d->%-4d' % (
        p['name'], p['rss_mb_at_warmup'], p['rss_mb_end'], 100 * p['rss_growth'], p['threads'][0],
        p['threads'][1], p['fds'][0], p['fds'][1]))
for f in m['failures']:
    print('[soak] failure: ' + f)
PY
fi
echo "[soak] plot: ${out}/soak.png"
exit "${status}"
