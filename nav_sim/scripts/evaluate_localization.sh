#!/usr/bin/env bash
# The localization evaluation of nav_kalman (on the workstation side: nav_sim's simulator): many seeds of long runs in the Fig. 9 room
# (the Fig. 7 world: same room and reflectors, disturbances at 100 s and 200 s), the
# simulator driving open-loop on a circle at 0.45 m/s, NAV200 at 8 Hz, +-3 % range and
# +-0.1 deg bearing noise, wheel slip; EKF vs triangulation alone vs odometry alone, and
# the recovery after each disturbance. Needs a built workspace (scripts/build.sh).
#   nav_sim/scripts/evaluate_localization.sh [SEEDS] [DURATION_S]
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
exec "${repo}/build/devel/lib/nav_sim/evaluate_localization" --world "${repo}/nav_world/worlds/fig7.yaml" \
  --seeds "${1:-10}" --duration "${2:-300}"
