#!/usr/bin/env bash
# What the robot side costs a robot PC (README, "Footprint"): nav_bringup/robot.launch on
# the emulated devices at real time, every sensor streaming, measured from /proc for a
# minute: CPU, memory, threads and open files per process, messages per second per topic,
# and the robot side's total against its targets (<= 15 % of one core, <= 250 MB).
#
#   scripts/footprint.sh [WORLD] [SECONDS] [--protocol nav350_landmark] [--out DIR]
#
# WORLD defaults to nav_world/worlds/fig9.yaml, SECONDS to 60. Runs as root inside a
# private network namespace (unshare -n, lo up, multicast routed on it) so that the LCM
# link stays on this machine. Builds first when build/ has no devel space. Writes
# out/footprint/footprint.json; exits 1 when a target is missed.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-${repo}/build}"
world="${repo}/nav_world/worlds/fig9.yaml"
seconds=60
if [[ $# -gt 0 && "$1" != --* ]]; then world="$1"; shift; fi
if [[ $# -gt 0 && "$1" != --* ]]; then seconds="$1"; shift; fi
[[ -f "${world}" ]] || { echo "footprint.sh: no world file ${world}" >&2; exit 2; }
((EUID == 0)) || { echo "footprint.sh: needs root (a private network namespace for LCM)" >&2; exit 2; }

export PATH="/usr/bin:/bin:${PATH}"
if [[ ! -f "${build_dir}/devel/setup.bash" ]]; then
  "${repo}/scripts/install_deps.sh"
  "${repo}/scripts/build.sh"
fi
set +u
# shellcheck disable=SC1091
source "${build_dir}/devel/setup.bash"
set -u

cd "${repo}"
exec unshare -n bash -c 'ip link set lo up && ip route add 224.0.0.0/4 dev lo && exec "$@"' netns \
  rosrun nav_hil footprint --world "${world}" --duration "${seconds}" --out "${repo}/out/footprint" "$@"
