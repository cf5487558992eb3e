#!/usr/bin/env bash
# The README's test command, and what .ci/run calls: every quality gate, in order, each
# timed. Installs what is missing itself (scripts/install_deps.sh).
#
#   scripts/test.sh                   all stages
#   scripts/test.sh tests lint        only these stages, in the order given
#
# Stages:
#   tests  build with -Werror (build/) and run the whole ctest suite    scripts/ctest.sh
#   robot  the robot side alone in a clean workspace: no simulator,      scripts/robot_only_build.sh
#          no OpenCV built or linked, robot.launch from the install space
#   lint   clang-format --dry-run --Werror, clang-tidy on our sources   scripts/lint.sh
#   asan   AddressSanitizer + UBSan build (build-asan/), whole suite    scripts/sanitize.sh address
#   tsan   ThreadSanitizer build (build-tsan/), the gtests              scripts/sanitize.sh thread
#   fuzz   libFuzzer: the serial parsers, the LCM decoders, NAV350 -> ROS, 60 s each    scripts/fuzz.sh
# Stops at the first failing stage.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
stages=("$@")
((${#stages[@]} > 0)) || stages=(tests robot lint asan tsan fuzz)

"${repo}/scripts/install_deps.sh"

summary=()
for stage in "${stages[@]}"; do
  start=${SECONDS}
  echo "===== [test.sh] stage ${stage}"
  case "${stage}" in
    tests) "${repo}/scripts/ctest.sh" ;;
    robot) "${repo}/scripts/robot_only_build.sh" ;;
    lint) "${repo}/scripts/lint.sh" ;;
    asan) "${repo}/scripts/sanitize.sh" address ;;
    tsan) "${repo}/scripts/sanitize.sh" thread ;;
    fuzz) "${repo}/scripts/fuzz.sh" ;;
    *)
      echo "test.sh: unknown stage '${stage}' (tests, robot, lint, asan, tsan, fuzz)" >&2
      exit 2
      ;;
  esac
  summary+=("$(printf '%-6s %4d s' "${stage}" $((SECONDS - start)))")
  echo "===== [test.sh] stage ${stage} passed in $((SECONDS - start)) s"
done
echo "===== [test.sh] all stages passed:"
printf '  %s\n' "${summary[@]}"
