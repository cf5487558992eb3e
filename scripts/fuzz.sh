#!/usr/bin/env bash
# Stage "fuzz" of scripts/test.sh: the libFuzzer targets of the serial protocol parsers
# (NAV200, LMS2xx, NAV350 CoLa-A; nav_drivers/fuzz/), built with clang
# (-fsanitize=fuzzer,address,undefined) straight from the ROS-free sources, each run for
# FUZZ_SECONDS (default 60) from a seed corpus of valid telegrams. Any crash, sanitizer
# report, hang (-timeout) or memory blow-up (-rss_limit_mb) fails the stage; the
# reproducer is left in build-fuzz/.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${FUZZ_DIR:-${repo}/build-fuzz}"
seconds="${FUZZ_SECONDS:-60}"
mkdir -p "${out}"
cd "${out}"

flags=(-std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all -I "${repo}/nav_drivers/include" -I "${repo}/nav_world/include")
build_pids=()
for name in nav200 lms2xx nav350; do
  clang++ "${flags[@]}" "${repo}/nav_drivers/fuzz/${name}_parser_fuzzer.cpp" \
    "${repo}/nav_drivers/src/${name}_protocol.cpp" -o "${name}_fuzzer" &
  build_pids+=($!)
done
for pid in "${build_pids[@]}"; do wait "${pid}"; done

# Seeds: whole valid telegrams (published LMS2xx requests and replies; NAV200 requests
# and a position reply), so the fuzzer starts inside the grammar.
mkdir -p seeds/nav200 seeds/lms2xx seeds/nav350
printf '\x02\x05PP\x07' > seeds/nav200/position_request
printf '\x02\x11PP\xe8\x03\x00\x00\xfe\xff\xff\xff\x00\x40\x50\x05\xec' > seeds/nav200/position_reply
printf '\x02\x00\x02\x00\x20\x24\x34\x08' > seeds/lms2xx/continuous
printf '\x06\x02\x80\x03\x00\xa0\x00\x10\x16\x0a' > seeds/lms2xx/mode_ack
printf '\x02sAN mNEVAChangeState 0 3\x03' > seeds/nav350/change_state
printf '\x02sAN mNLMDGetData 0 0 1 0 1 0 2 0 1 1F40 15F90 1 1 7 0 0 5A 3E8 50 C 64 0 0 1 +1500 -200 1 1388 2BF20 0 0\x03' \
  > seeds/nav350/landmarks

# One fuzzer per core at a time (each runs single-threaded for its full time): the three
# parsers get the same ${seconds} s each as one after the other, in less wall time.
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
names=(nav200 lms2xx nav350)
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
echo "[fuzz] all three parsers: no crash, hang or sanitizer report"
