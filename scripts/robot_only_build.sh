#!/usr/bin/env bash
# The robot side builds and installs alone. Copies the packages into a clean catkin
# workspace, builds and installs only nav_bringup and what it depends on
# (catkin_make --only-pkg-with-deps), and fails unless:
#   - the packages built are exactly the robot set (no nav_sim, no nav_hil);
#   - nothing found or linked OpenCV or nav_sim (CMake cache, and ldd of every installed
#     library and program);
#   - robot.launch and every file it includes resolve from the install space alone.
# The build is unoptimised, without tests and without the benchmarks (a robot PC needs
# neither): it checks what gets built and installed, not how fast it runs.
#
#   scripts/robot_only_build.sh [WORKSPACE]     (default: a new temporary folder, removed)
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:${PATH}"
robot_set=(nav_bringup nav_description nav_drivers nav_fuzzy nav_kalman nav_ros_util
  nav_stack_msgs nav_tangent nav_world)

ws="${1:-}"
if [[ -z "${ws}" ]]; then
  ws="$(mktemp -d /tmp/nav_robot_ws.XXXXXX)"
  trap 'rm -rf "${ws}"' EXIT
fi
[[ ! -e "${ws}/src" ]] || { echo "robot_only_build: ${ws}/src exists: give an empty folder" >&2; exit 2; }
fail() { echo "ROBOT_ONLY_BUILD_FAILED: $*" >&2; exit 1; }

mkdir -p "${ws}/src"
# Every package of the repository (the workstation's too): the build must leave them out.
for pkg in "${repo}"/nav_*/; do
  cp -r "${pkg%/}" "${ws}/src/"
done
echo "[robot_only_build] ${ws}: catkin_make --only-pkg-with-deps nav_bringup, then install"
start=${SECONDS}
(
  cd "${ws}"
  catkin_make --only-pkg-with-deps nav_bringup \
    -DCMAKE_BUILD_TYPE=None -DCATKIN_ENABLE_TESTING=OFF -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
    -DPYTHON_EXECUTABLE=/usr/bin/python3 \
    -j"${JOBS:-2}" install > "${ws}/build.log" 2>&1
) || { tail -40 "${ws}/build.log" >&2; fail "the robot set does not build alone (${ws}/build.log)"; }
echo "[robot_only_build] built and installed in $((SECONDS - start)) s"

# (1) Exactly the robot set, built and installed.
built="$(cd "${ws}/build" && ls -d nav_*/ 2>/dev/null | tr -d / | sort | tr '\n' ' ')"
want="$(printf '%s\n' "${robot_set[@]}" | sort | tr '\n' ' ')"
[[ "${built}" == "${want}" ]] || fail "built packages: ${built}; the robot set is: ${want}"
installed="$(cd "${ws}/install/share" && ls -d nav_*/ | tr -d / | sort | tr '\n' ' ')"
[[ "${installed}" == "${want}" ]] || fail "installed packages: ${installed}; want: ${want}"

# (2) No OpenCV and no nav_sim, found or linked.
if grep -E '^OpenCV_DIR:PATH=/|^nav_sim_DIR:PATH=/' "${ws}/build/CMakeCache.txt"; then
  fail "CMake found OpenCV or nav_sim"
fi
linked=0
while IFS= read -r -d '' f; do
  file -b "${f}" | grep -q '^ELF' || continue
  if ldd "${f}" 2>/dev/null | grep -E 'libopencv|libnav_sim|libnav_hil'; then
    echo "  ^ linked by ${f#"${ws}"/}" >&2
    linked=1
  fi
done < <(find "${ws}/install/lib" -type f -print0)
((linked == 0)) || fail "an installed library or program links OpenCV or the simulator"

# (3) robot.launch resolves from the install space alone (a clean environment: nothing of
#     this repository or of another workspace on the package path).
world="${ws}/install/share/nav_world/worlds/fig8.yaml"
files="$(env -i HOME="${HOME}" PATH=/usr/bin:/bin bash -c '
  source "$1/install/setup.bash" && roslaunch --files nav_bringup robot.launch world:="$2"' \
  _ "${ws}" "${world}" 2>&1)" || { echo "${files}" >&2; fail "robot.launch does not resolve from the install space"; }
if grep -vE "^${ws}/install/|^/usr/share/" <<< "${files}" >&2; then
  fail "robot.launch reads files from outside the install space"
fi
echo "[robot_only_build] robot.launch resolves from the install space: $(wc -l <<< "${files}") files"
echo "[robot_only_build] passed: built and installed ${want}in $((SECONDS - start)) s; no OpenCV, no nav_sim"
