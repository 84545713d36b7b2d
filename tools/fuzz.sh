#!/usr/bin/env bash
# ddslam fuzzing: builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan; tools/setup.sh
# --fuzz installs clang and libFuzzer) and runs each for a bounded time, from its seed corpus
# (tests/fuzz/corpus/NAME) plus what earlier runs here found (build-fuzz/corpus/NAME).
#   tools/fuzz.sh [--seconds N] [--jobs J] [--seed S] [TARGET...]
#   default: 30 s per target, nproc at a time, libFuzzer seed 1 (the same mutations on every machine)
# Prints one line per target (executions, coverage, corpus, peak RSS) and a markdown table. A crash,
# leak, timeout or sanitizer report fails the run; the input is kept in build-fuzz/artifacts/ with the
# command that replays it. Found crashers become regression inputs in tests/fuzz/regressions/NAME/
# (every ctest build replays them: ctest -L fuzz).
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=30
jobs="$(nproc)"
seed=1
targets=()
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "${BASH_SOURCE[0]}"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done

"$repo_root/tools/setup.sh" --fuzz
build_dir="${DDSLAM_BUILD_DIR:-$repo_root/build-fuzz}"
if ((${#targets[@]} == 0)); then
  for program in "$build_dir"/fuzz/*_fuzz; do
    name="$(basename "$program")"
    targets+=("${name%_fuzz}")
  done
fi
for t in "${targets[@]}"; do
  [[ -x "$build_dir/fuzz/${t}_fuzz" ]] || { echo "fuzz.sh: no target '$t' (see tests/fuzz/targets)" >&2; exit 2; }
done

results="$build_dir/results"
mkdir -p "$results" "$build_dir/artifacts"
export DDSLAM_SOURCE_DIR="$repo_root"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

run_one() {
  local t="$1"
  mkdir -p "$build_dir/corpus/$t"
  local seeds=("$repo_root/tests/fuzz/corpus/$t")
  [[ -d "$repo_root/tests/fuzz/regressions/$t" ]] && seeds+=("$repo_root/tests/fuzz/regressions/$t")
  local rc=0
  "$build_dir/fuzz/${t}_fuzz" -max_total_time="$seconds" -seed="$seed" -print_final_stats=1 -rss_limit_mb=2560 -timeout=25 \
    -artifact_prefix="$build_dir/artifacts/$t-" "$build_dir/corpus/$t" "${seeds[@]}" \
    >"$results/$t.log" 2>&1 || rc=$?
  echo "$rc" >"$results/$t.rc"
}

start=$(date +%s)
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

failed=0
table="| target | seconds | executions | exec/s | coverage (edges) | features | corpus | peak RSS MB | result |
|---|---|---|---|---|---|---|---|---|"
for t in "${targets[@]}"; do
  log="$results/$t.log"
  rc="$(cat "$results/$t.rc")"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rss="$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)"
  last="$(grep -E '^#[0-9]+' "$log" | tail -1 || true)"
  cov="$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")"
  ft="$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")"
  corp="$(sed -n 's/.* corp: \([0-9]*\)\/.*/\1/p' <<<"$last")"
  per_s=$(( ${execs:-0} / seconds ))
  if [[ "$rc" == "0" ]]; then
    result="no crash"
  else
    failed=1
    artifact="$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)"
    reason="$(grep -m1 -E 'ERROR: |SUMMARY: |runtime error' "$log" || echo "exit $rc")"
    result="FAILED: $reason"
    echo "fuzz.sh: $t failed: $reason" >&2
    echo "fuzz.sh:   log $log" >&2
    [[ -n "$artifact" ]] && echo "fuzz.sh:   replay: $build_dir/fuzz/${t}_fuzz $artifact" >&2
  fi
  printf 'fuzz.sh: %-15s %8s execs (%s/s)  cov %s  ft %s  corpus %s  rss %s MB  %s\n' \
    "$t" "${execs:-?}" "$per_s" "${cov:-?}" "${ft:-?}" "${corp:-?}" "${rss:-?}" "$result"
  table+=$'\n'"| $t | $seconds | ${execs:-?} | $per_s | ${cov:-?} | ${ft:-?} | ${corp:-?} | ${rss:-?} | $result |"
done
echo
echo "$table" | tee "$results/table.md"
echo
echo "fuzz.sh: ${#targets[@]} targets, $seconds s each, $(( $(date +%s) - start )) s in all (table: $results/table.md)"
exit "$failed"
