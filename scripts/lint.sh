#!/usr/bin/env bash
# Source gates (README, "Quality gates"):
#   1. clang-format --dry-run --Werror on every C++ file of the stack (.clang-format);
#   2. clang-tidy (.clang-tidy) on every .cpp the build compiles, generated code excluded.
# clang-tidy needs compile_commands.json: the build folder's (BUILD_DIR, default build/),
# which scripts/build.sh writes (run here first when missing). Exits non-zero on any finding.
#
#   scripts/lint.sh            both gates
#   scripts/lint.sh format     clang-format only (no build needed)
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-${repo}/build}"
what="${1:-all}"
cd "${repo}"

mapfile -t sources < <(git ls-files -- 'nav_*/*.cpp' 'nav_*/*.h' 'nav_*/*.c')
echo "[lint] clang-format: ${#sources[@]} files"
clang-format --dry-run --Werror "${sources[@]}"
[[ "${what}" == format ]] && exit 0

# clang-tidy reads the compile commands and the generated message headers of a build.
if [[ ! -f "${build_dir}/compile_commands.json" ]]; then
  echo "[lint] no ${build_dir}/compile_commands.json: building first"
  BUILD_DIR="${build_dir}" "${repo}/scripts/build.sh"
fi
# Every translation unit of ours that the build compiles (tests, benchmarks and tools
# too; the libFuzzer targets are clang-only and built by scripts/fuzz.sh, not here).
mapfile -t units < <(git ls-files -- 'nav_*/*.cpp' | sed "s|^|${repo}/|" |
  /usr/bin/python3 -c '
import json, sys
known = {e["file"] for e in json.load(open(sys.argv[1]))}
for line in sys.stdin:
    if line.strip() in known:
        print(line.strip())' "${build_dir}/compile_commands.json")
echo "[lint] clang-tidy: ${#units[@]} translation units, -j${JOBS:-2}"
log="${build_dir}/clang-tidy.log"
status=0
run-clang-tidy -p "${build_dir}" -j "${JOBS:-2}" -quiet "${units[@]}" > "${log}" 2>&1 || status=$?
# run-clang-tidy colours its output whatever the terminal; strip that for the log.
sed -i 's/\x1b\[[0-9;]*m//g' "${log}"
if grep -qE "^/.*: (error|warning): " "${log}" || ((status != 0)); then
  grep -E -A3 "^/.*: (error|warning): " "${log}" || tail -40 "${log}"
  echo "[lint] clang-tidy: findings above (whole log: ${log})" >&2
  exit 1
fi
echo "[lint] clang-tidy: clean"
