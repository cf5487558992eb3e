#!/usr/bin/env bash
# Sanitizer gates (README, "Quality gates"): builds the workspace with sanitizers in a
# folder of its own and runs the test suite there through scripts/ctest.sh.
#
#   scripts/sanitize.sh            AddressSanitizer + UndefinedBehaviorSanitizer, every test
#   scripts/sanitize.sh thread     ThreadSanitizer, the gtests and the whole stack on Fig. 9
#                                  with 4 worker threads (NAV_TSAN_SKIP_STACK=1: gtests only)
#   scripts/sanitize.sh address -R planner   extra arguments go to ctest
#
# Reports are written to files (log_path) rather than stderr, because some processes'
# exit codes are not looked at by their parents: a nodelet manager stopped by roslaunch
# at the end of a rostest, a binary run by a Python test that only checks its output.
# Any report file fails the run, whatever ctest said. The nodelet manager is not built by
# us, so the runtime is preloaded into it (NAV_MANAGER_PREFIX, nav_ros_util/launch/manager.launch).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-address}"
shift || true

case "${mode}" in
  address)
    sanitize="address,undefined"
    build_dir="${BUILD_DIR:-${repo}/build-asan}"
    preload="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
    ctest_args=("$@")
    # The Fig. 7 disturbance runs (nav_sim/test/test_scenarios.py): 2 seeds here, 5 in
    # the plain build (one takes about 1.5 min under ASan).
    export NAV_FIG7_SEEDS="${NAV_FIG7_SEEDS:-2}"
    # Fig. 8, Fig. 9 and the room: seed 1 here, 1-3 in the plain build (the statistics are
    # the plain build's to check; this stage looks for memory errors on the same code paths).
    export NAV_SCENARIO_SEEDS="${NAV_SCENARIO_SEEDS:-1}"
    # The random routes with obstacles (test_scenarios.py): 1 here, 10 in the plain build.
    export NAV_RANDOM_ROUTES="${NAV_RANDOM_ROUTES:-1}"
    # The tests of tooling around the stack skip here what only the plain build needs to
    # check: nav_sim's test_two_hosts (rviz, rosbag and the network, on the Fig. 9 stack
    # that test_scenarios runs here anyway), test_replay_run's second replay (the
    # comparison on a wrong map, Python) and the first replay's tolerances (the nodelets'
    # timing under ASan is not the live run's). This stage checks the nodelets' memory.
    export NAV_TOOLING_ONCE="${NAV_TOOLING_ONCE:-1}"
    ;;
  thread)
    sanitize="thread"
    build_dir="${BUILD_DIR:-${repo}/build-tsan}"
    preload="$(gcc -print-file-name=libtsan.so)"
    # The gtests: the stack's own code without a ROS master; then (below) the whole stack
    # on Fig. 9. The rostests and the hardware-in-the-loop test are not run under TSan:
    # Debian's ROS libraries are not built with it (scripts/sanitizers/tsan.supp).
    ctest_args=(-R "${NAV_TSAN_TESTS:-_gtest_}" "$@")
    ;;
  *)
    echo "sanitize.sh: unknown mode '${mode}' (address or thread)" >&2
    exit 2
    ;;
esac


reports="${build_dir}/sanitizer-reports"
rm -rf "${reports}"
mkdir -p "${reports}"
supp="${repo}/scripts/sanitizers"

export BUILD_DIR="${build_dir}"
# The Google Benchmarks are not built here: nothing runs them under a sanitizer (the plain
# build compiles and lints them; their figures come from optimised builds).
export NAV_CMAKE_ARGS="-DNAV_SANITIZE=${sanitize} -DNAV_WERROR=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON ${NAV_CMAKE_ARGS:-}"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:log_path=${reports}/asan"
export LSAN_OPTIONS="suppressions=${supp}/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=${reports}/ubsan"
# Frames with the module's full path and offset, so that tsan_filter.py can symbolize
# offline what the process's own symbolizer could not.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=${supp}/tsan.supp:log_path=${reports}/tsan:stack_trace_format='    #%n %f %S (%m+%o)'"
export NAV_MANAGER_PREFIX="env LD_PRELOAD=${preload}"

# Canary: a program with a known bug, built with the same flags and run with the same
# options, must leave a report where the check below looks. A gate that cannot see a bug
# is worse than none.
canary="${reports}/canary"
if [[ "${mode}" == address ]]; then
  printf '%s\n' '#include <cstdio>' \
    'int main(int argc, char**) { int* p = new int[4]; p[0] = argc; p = nullptr;' \
    '  std::printf("%d\\n", argc); return 0; }' > "${canary}.cpp"
else
  printf '%s\n' '#include <thread>' 'int shared = 0;' \
    'int main() { std::thread t([] { ++shared; }); ++shared; t.join(); return shared; }' \
    > "${canary}.cpp"
fi
g++ -std=c++17 -g -fsanitize="${sanitize}" -fno-omit-frame-pointer "${canary}.cpp" \
  -o "${canary}" -pthread
"${canary}" > /dev/null 2>&1 || true
shopt -s nullglob
canary_reports=("${reports}"/{asan,ubsan,tsan}.*)
if ((${#canary_reports[@]} == 0)); then
  echo "[sanitize] ${mode}: the canary's bug left no report in ${reports}: gate broken" >&2
  exit 1
fi
if [[ "${mode}" == thread ]]; then
  # The filter must keep the canary's race, and print it (a crash of the script is no pass).
  kept="$(python3 "${supp}/tsan_filter.py" "${supp}/tsan.supp" "${canary_reports[@]}" 2>/dev/null)" || true
  if [[ "${kept}" != *"WARNING: ThreadSanitizer: data race"* ]]; then
    echo "[sanitize] thread: tsan_filter.py did not keep the canary's race: gate broken" >&2
    exit 1
  fi
fi
rm -f "${canary}" "${canary}.cpp" "${canary_reports[@]}"
echo "[sanitize] ${mode}: canary reported, as it must"

status=0
"${repo}/scripts/ctest.sh" "${ctest_args[@]}" || status=$?

if [[ "${mode}" == thread && -z "${NAV_TSAN_SKIP_STACK:-}" ]]; then
  # The whole stack under TSan: the Fig. 9 scenario (obstacles found on the way, every
  # nodelet busy) with the manager on 4 worker threads, so that the nodelets' callbacks,
  # timers and the simulator's thread really run side by side. Debian's ROS libraries are
  # not instrumented: ignore_noninstrumented_modules keeps TSan out of their own
  # interceptor calls (tsan.supp says why each remaining suppression is ROS's). A report
  # does not stop the run (halt_on_error=0, exitcode=0): tsan_filter.py below judges the
  # reports, with the same suppressions, after symbolizing offline what the process's
  # symbolizer left "<null>" (it did so in one CI run for all of libnav_sim_nodelet.so).
  echo "[sanitize] thread: the whole stack, Fig. 9, 4 worker threads"
  export PATH="/usr/bin:/bin:${PATH}"
  set +u
  # shellcheck disable=SC1091
  source "${build_dir}/devel/setup.bash"
  set -u
  TSAN_OPTIONS="${TSAN_OPTIONS}:ignore_noninstrumented_modules=1:halt_on_error=0:exitcode=0" \
    rosrun nav_sim run_scenario --world "${repo}/nav_world/worlds/fig9.yaml" \
    --out "${build_dir}/tsan_fig9" --arg num_worker_threads:=4 --progress-period 10 \
    > "${build_dir}/tsan_fig9.json" || status=$?
fi

found=("${reports}"/*)
if [[ "${mode}" == thread ]] && ((${#found[@]} > 0)); then
  if ! python3 "${supp}/tsan_filter.py" "${supp}/tsan.supp" "${found[@]}"; then
    echo "[sanitize] thread: report(s) above" >&2
    exit 1
  fi
elif ((${#found[@]} > 0)); then
  for f in "${found[@]}"; do
    echo "===== sanitizer report ${f}"
    cat "${f}"
  done
  echo "[sanitize] ${mode}: ${#found[@]} report(s) above" >&2
  exit 1
fi
if ((status != 0)); then
  echo "[sanitize] ${mode}: tests failed (exit ${status})" >&2
  exit "${status}"
fi
echo "[sanitize] ${mode}: no reports, all tests passed"
