#!/usr/bin/env bash
# Builds the workspace out of source: build/ (CMake, catkin) with the devel space in
# build/devel. Builds the default targets and the test binaries (catkin builds gtests
# only in the `tests` target).
#
#   scripts/build.sh                 RelWithDebInfo, -j2
#   BUILD_TYPE=Debug scripts/build.sh
#   BUILD_DIR=/tmp/b NAV_CMAKE_ARGS="-DNAV_SANITIZE=address" scripts/build.sh
#
# Debian's ROS Python modules live in /usr/lib/python3/dist-packages, which a pyenv
# python3 first on PATH does not see; /usr/bin goes first for the whole build.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-${repo}/build}"
build_type="${BUILD_TYPE:-RelWithDebInfo}"
jobs="${JOBS:-2}"
export PATH="/usr/bin:/bin:${PATH}"

mkdir -p "${build_dir}"
# catkin searches the source tree for package.xml files; keep it out of the build folder.
touch "${build_dir}/CATKIN_IGNORE"
# catkin caches the test environment at configure time and only puts folders that exist
# then on PYTHONPATH: make the devel space's Python folder first, so that Python tests
# of a first build find the generated message modules.
mkdir -p "${build_dir}/devel/lib/python3/dist-packages"

read -r -a extra_args <<< "${NAV_CMAKE_ARGS:-}"
cmake -S "${repo}" -B "${build_dir}" \
  -DCMAKE_BUILD_TYPE="${build_type}" \
  -DCATKIN_DEVEL_PREFIX="${build_dir}/devel" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_ENABLE_TESTING=ON \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  "${extra_args[@]}"
cmake --build "${build_dir}" -- -j"${jobs}"
cmake --build "${build_dir}" --target tests -- -j"${jobs}"
echo "[build] done: source ${build_dir}/devel/setup.bash"
