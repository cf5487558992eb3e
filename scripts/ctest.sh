#!/usr/bin/env bash
# Stage "tests" of scripts/test.sh: installs what is missing, builds, and runs every test
# (gtests, Python tests, rostests, catkin_lint) through ctest. Exits non-zero on any
# build or test failure.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-${repo}/build}"

"${repo}/scripts/install_deps.sh"
# Warnings are errors in every gated build (the flags: CMakeLists.txt at the root).
NAV_CMAKE_ARGS="-DNAV_WERROR=ON ${NAV_CMAKE_ARGS:-}" "${repo}/scripts/build.sh"

export PATH="/usr/bin:/bin:${PATH}"
# Loopback master (each rostest starts its own on a free port); logs stay in the build.
export ROS_MASTER_URI="http://127.0.0.1:11311"
export ROS_IP=127.0.0.1
export ROS_HOME="${build_dir}/ros_home"
export PYTHONUNBUFFERED=1
set +u
# shellcheck disable=SC1091
source "${build_dir}/devel/setup.bash"
set -u

cd "${build_dir}"
ctest --output-on-failure --no-tests=error -j"${JOBS:-2}" "$@"
