#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) in ./build-fuzz with clang, -fsanitize=fuzzer,address,
# undefined, and runs each for SECONDS (default 60) on a temporary corpus seeded from cases/ and
# fuzz/seeds/. Two targets run at a time (2 cores). A finding (crash, sanitizer report, uncaught
# exception, hang > 10 s, > 2 GB RSS) fails the script; its input is kept in
# build-fuzz/artifacts/TARGET/ (reproduce: build-fuzz/TARGET build-fuzz/artifacts/TARGET/crash-...).
# Usage: bash scripts/fuzz.sh [SECONDS] [TARGET ...]     (docs/reliability.md)
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_case_file fuzz_case_overrides fuzz_profile fuzz_ground_motion)

werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DQUAKERAIL_BUILD_FUZZERS=ON -DQUAKERAIL_BUILD_TESTS=OFF -DQUAKERAIL_BUILD_BENCHMARKS=OFF \
  -DQUAKERAIL_SANITIZE=fuzzer-no-link,address,undefined -DQUAKERAIL_WARNINGS_AS_ERRORS=$werror >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}"

# Seeds: every case file; profiles and records with the byte that picks the reader in front
# (fuzz_profile: 0 wheel, 1 rail, 2 track side; fuzz_ground_motion: 0 AT2, 1 CSV g, 2 CSV m/s^2,
# 3 target spectrum).
work="$(mktemp -d /tmp/quakerail-fuzz.XXXXXX)"
trap 'rm -rf "$work"' EXIT
seed() {  # seed TARGET PREFIX_BYTE FILE
  mkdir -p "$work/$1"
  { printf "\\x$2"; cat "$3"; } >"$work/$1/$2_$(basename "$3")"
}
for t in "${targets[@]}"; do mkdir -p "$work/$t" "build-fuzz/artifacts/$t"; done
cp cases/*.yaml "$work/fuzz_case_file/" 2>/dev/null || true
# Not the sixteen-car case: building its 256 bodies under the fuzzer's instrumentation takes longer
# than the per-input timeout, and its keys are the three-car cases'.
rm -f "$work/fuzz_case_file/sixteen_car_in_phase_1Hz.yaml"
cp fuzz/seeds/overrides/* "$work/fuzz_case_overrides/" 2>/dev/null || true
# Reference data: cases/data and, where it is checked out beside the repository, ../shared/reference.
refs=(cases/data)
[ -d ../shared/reference ] && refs+=(../shared/reference)
while IFS= read -r f; do
  case "$f" in
    *.prw) seed fuzz_profile 00 "$f" ;;
    *.prr) seed fuzz_profile 01 "$f" ;;
    *.dat) seed fuzz_profile 00 "$f"; seed fuzz_profile 01 "$f" ;;
    *.AT2 | *.at2) seed fuzz_ground_motion 00 "$f" ;;
    *.csv) seed fuzz_ground_motion 01 "$f"; seed fuzz_ground_motion 02 "$f" ;;
  esac
done < <(find "${refs[@]}" tests/contact/data tests/excitation/data -type f)
seed fuzz_profile 02 tests/contact/data/bad_loop_guard.dat
seed fuzz_ground_motion 03 cases/data/ground_motions/synthetic/target_broadband.csv
seed fuzz_ground_motion 03 tests/study/data/suite/target.csv

# Dictionary of the case targets: every case-file key (docs/case_file.md) and enum value.
dict="$work/case_keys.dict"
grep -o '^| `[A-Za-z_0-9.]\+`' docs/case_file.md | tr -d '|` ' | sort -u | sed 's/.*/"&:"/' >"$dict"
grep -o '`[a-z_0-9]\+`' docs/case_file.md | tr -d '`' | sort -u | sed 's/.*/"&"/' >>"$dict"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:suppressions=$PWD/scripts/sanitizers/lsan.supp"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers/lsan.supp"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
run() {  # run TARGET -> log in build-fuzz/TARGET.log
  local t="$1" extra=()
  case "$t" in fuzz_case_*) extra=(-dict="$dict") ;; esac
  if build-fuzz/"$t" "${extra[@]}" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
       -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t/" "$work/$t" >"build-fuzz/$t.log" 2>&1; then
    echo "fuzz: $t: no finding in ${secs} s ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/$t.log" | grep -o '[0-9]*$') inputs)"
  else
    echo "fuzz: $t: FINDING (build-fuzz/$t.log, input in build-fuzz/artifacts/$t/)"
    grep -m 20 -E 'ERROR|SUMMARY|runtime error|terminate|Test unit written|#[0-9]+ 0x' "build-fuzz/$t.log" || tail -30 "build-fuzz/$t.log"
    return 1
  fi
}
status=0
pids=()
for t in "${targets[@]}"; do
  run "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$(nproc)" ]; then wait "${pids[0]}" || status=1; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
