#!/usr/bin/env bash
# Stage "fuzz" of scripts/test.sh: libFuzzer targets (nav_drivers/fuzz/), built with clang
# (-fsanitize=fuzzer,address,undefined) straight from the sources, each run for
# FUZZ_SECONDS (default 60) from a seed corpus of valid input:
#   nav200, lms2xx, nav350  the serial protocol parsers (ROS-free)
#   lcm_packets             the checked LCM packet decoders (the bridge's and the
#                           microcontroller's packets; headers from lcm-gen here)
#   nav350_ros              a NAV350 answer through Nav350Session and toReflectorScan to the
#                           /nav200/reflectors message (ROS message headers from the
#                           workspace build, BUILD_DIR, default build/: the tests stage)
# Any crash, sanitizer report, hang (-timeout) or memory blow-up (-rss_limit_mb) fails the
# stage; the reproducer is left in build-fuzz/.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${FUZZ_DIR:-${repo}/build-fuzz}"
seconds="${FUZZ_SECONDS:-60}"
mkdir -p "${out}"
cd "${out}"

build_dir="${BUILD_DIR:-${repo}/build}"
msg_include="${build_dir}/devel/include"
if [[ ! -f "${msg_include}/nav_stack_msgs/ReflectorScan.h" ]]; then
  echo "fuzz.sh: ${msg_include}/nav_stack_msgs/ReflectorScan.h missing: build the workspace" \
    "first (scripts/build.sh, or the tests stage)" >&2
  exit 1
fi
# The nav_lcm C++ types, as nav_drivers' CMakeLists generates them.
mkdir -p include/nav_drivers
lcm-gen -x --cpp-hpath include/nav_drivers "${repo}"/nav_drivers/lcm/*.lcm > /dev/null

src="${repo}/nav_drivers/src"
includes=(-I "${repo}/nav_drivers/include" -I "${repo}/nav_world/include" -I "${out}/include")
flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all "${includes[@]}")
build_pids=()
for name in nav200 lms2xx nav350; do
  clang++ "${flags[@]}" "${repo}/nav_drivers/fuzz/${name}_parser_fuzzer.cpp" \
    "${src}/${name}_protocol.cpp" -o "${name}_fuzzer" &
  build_pids+=($!)
done
clang++ "${flags[@]}" "${repo}/nav_drivers/fuzz/lcm_packets_fuzzer.cpp" "${src}/lcm_packets.cpp" \
  -o lcm_packets_fuzzer &
build_pids+=($!)
clang++ "${flags[@]}" -I "${repo}/nav_ros_util/include" -I "${msg_include}" \
  "${repo}/nav_drivers/fuzz/nav350_ros_fuzzer.cpp" "${src}/nav350_session.cpp" \
  "${src}/device_session.cpp" "${src}/nav350_protocol.cpp" "${src}/ros/conversions.cpp" \
  -lrostime -lcpp_common -lroscpp_serialization -o nav350_ros_fuzzer &
build_pids+=($!)
clang++ -std=c++17 -O1 "${includes[@]}" "${repo}/nav_drivers/fuzz/lcm_seeds.cpp" \
  "${src}/lcm_packets.cpp" -o lcm_seeds &
build_pids+=($!)
build_failed=0
for pid in "${build_pids[@]}"; do wait "${pid}" || build_failed=1; done
((build_failed == 0)) || { echo "fuzz.sh: a fuzzer did not build" >&2; exit 1; }

# Seeds: whole valid telegrams and packets, so the fuzzers start inside the grammar
# (published LMS2xx requests and replies; NAV200 requests and a position reply; NAV350
# answers, for nav350_ros after the options byte; one packet of each LCM type).
mkdir -p seeds/nav200 seeds/lms2xx seeds/nav350 seeds/nav350_ros seeds/lcm_packets
printf '\x02\x05PP\x07' > seeds/nav200/position_request
printf '\x02\x11PP\xe8\x03\x00\x00\xfe\xff\xff\xff\x00\x40\x50\x05\xec' > seeds/nav200/position_reply
printf '\x02\x00\x02\x00\x20\x24\x34\x08' > seeds/lms2xx/continuous
printf '\x06\x02\x80\x03\x00\xa0\x00\x10\x16\x0a' > seeds/lms2xx/mode_ack
printf '\x02sAN mNEVAChangeState 0 3\x03' > seeds/nav350/change_state
landmarks='\x02sAN mNLMDGetData 0 0 1 0 1 0 2 0 1 1F40 15F90 1 1 7 0 0 5A 3E8 50 C 64 0 0 1 +1500 -200 1 1388 2BF20 0 0\x03'
printf "${landmarks}" > seeds/nav350/landmarks
printf "\xc0${landmarks}" > seeds/nav350_ros/landmarks_ids
printf "\x40${landmarks}" > seeds/nav350_ros/landmarks
printf '\x40\x02sAN mNLMDGetData 0 0 1 0 1 0 1 0 1 1F40 0 0 0\x03' > seeds/nav350_ros/bearing_zero
./lcm_seeds seeds/lcm_packets

# One fuzzer per core at a time (each runs single-threaded for its full time): every
# target gets the same ${seconds} s as one after the other would, in less wall time.
run_one() {
  local name="$1"
  mkdir -p "corpus/${name}"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "./${name}_fuzzer" -max_total_time="${seconds}" -timeout=5 -rss_limit_mb=2048 \
    -print_final_stats=1 "corpus/${name}" "seeds/${name}" > "${name}.log" 2>&1
}
jobs_max="${JOBS:-2}"
declare -A status_of
running=()
finish_oldest() {
  local name="${running[0]}" pid_status=0
  running=("${running[@]:1}")
  wait "${pid_of[${name}]}" || pid_status=$?
  status_of[${name}]=${pid_status}
}
declare -A pid_of
names=(nav200 lms2xx nav350 lcm_packets nav350_ros)
for name in "${names[@]}"; do
  # All run for the same time: the oldest finishes first.
  ((${#running[@]} < jobs_max)) || finish_oldest
  echo "[fuzz] ${name}: ${seconds} s"
  run_one "${name}" &
  pid_of[${name}]=$!
  running+=("${name}")
done
while ((${#running[@]} > 0)); do finish_oldest; done
failed=()
for name in "${names[@]}"; do
  echo "[fuzz] ${name}:"
  grep -E "stat::number_of_executed_units|Done|ERROR|SUMMARY" "${name}.log" || true
  if ((status_of[${name}] != 0)); then
    tail -60 "${name}.log"
    echo "[fuzz] ${name}: FAILED (exit ${status_of[${name}]}); reproducer: $(ls -t crash-* leak-* timeout-* oom-* 2>/dev/null | head -1)" >&2
    failed+=("${name}")
  fi
done
((${#failed[@]} == 0)) || exit 1
echo "[fuzz] all ${#names[@]} targets: no crash, hang or sanitizer report"
