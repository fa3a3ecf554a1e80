#!/usr/bin/env bash
# Runs every libFuzzer target of a SPECULAR_FUZZ=ON build.
#   tests/fuzz/run_fuzzers.sh BUILD_DIR replay [TARGET...]
#   tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS_PER_TARGET [TARGET...]
# Each target starts from a fresh seed corpus (specular_fuzz_corpus, written to
# BUILD_DIR/fuzz-corpus/, reproducers of past findings included), so a fixed
# crash stays fixed. Fails on a crash, a leak, a hang (an input running over
# 10 s), a single allocation over 512 MB or a process over 2 GB; the input that
# did it is saved under BUILD_DIR/fuzz-artifacts/. Targets run as many at a
# time as there are cores.
#
# `replay` executes the seed corpus only: the same inputs on every machine,
# which is what CI gates on. SECONDS mutates from the seeds for that long (a
# new seed each run unless FUZZ_SEED is set): a hunt for new findings, run
# before landing. A hunt is not reproducible across machines even with a fixed
# seed (libFuzzer's comparison tracing feeds pointer values, which differ with
# address layout and build path, into its dictionary), so it is no CI gate; a
# finding becomes a reproducer in make_corpus.cpp and so part of `replay`.
here=$(cd "$(dirname "$0")" && pwd)
usage="usage: run_fuzzers.sh BUILD_DIR replay|SECONDS [TARGET...]"
build=${1:?$usage}
mode=${2:?$usage}
[[ $mode == replay || $mode =~ ^[1-9][0-9]*$ ]] || { echo "$usage" >&2; exit 2; }
shift $(($# < 2 ? $# : 2))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(gltf glb exr cli solver)

# Stacks with file and line for UBSan reports too (ASan's have them by default).
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

corpus=$build/fuzz-corpus
artifacts=$build/fuzz-artifacts
logs=$build/fuzz-logs
rm -rf "$corpus" "$logs"
mkdir -p "$artifacts" "$logs"
"$build/bin/specular_fuzz_corpus" "$corpus"

dictionary_of() {
  case "$1" in
    gltf | glb) echo "$here/dictionaries/gltf.dict" ;;
    *) echo "$here/dictionaries/$1.dict" ;;
  esac
}

run_target() {
  local target=$1 inputs=("$corpus/$1")
  local options=(-reload=0)
  if [ "$mode" = replay ]; then
    options+=(-runs=0)
  else
    options+=(-seed="${FUZZ_SEED:-0}" -max_total_time="$mode")
  fi
  options+=(
    -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1 -artifact_prefix="$artifacts/$target-")
  local dictionary
  dictionary=$(dictionary_of "$target")
  [ -f "$dictionary" ] && options+=(-dict="$dictionary")
  # New inputs go to the first folder (the generated corpus), never to the repository.
  "$build/bin/specular_fuzz_$target" "${options[@]}" "${inputs[@]}" >"$logs/$target.log" 2>&1
}

failed=()
pids=()
names=()
jobs_at_once=$(nproc)
wait_for_one() {
  if ! wait "${pids[0]}"; then failed+=("${names[0]}"); fi
  pids=("${pids[@]:1}")
  names=("${names[@]:1}")
}
for target in "${targets[@]}"; do
  [ ${#pids[@]} -lt "$jobs_at_once" ] || wait_for_one
  run_target "$target" &
  pids+=($!)
  names+=("$target")
done
while [ ${#pids[@]} -gt 0 ]; do wait_for_one; done

printf '%-8s %-6s %12s %8s\n' target result executions "exec/s"
for target in "${targets[@]}"; do
  log=$logs/$target.log
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  result=ok
  [[ " ${failed[*]:-} " == *" $target "* ]] && result=FAILED
  printf '%-8s %-6s %12s %8s\n' "$target" "$result" "${runs:-?}" "${rate:-?}"
done
for target in "${failed[@]:-}"; do
  [ -n "$target" ] || continue
  echo
  echo "=== specular_fuzz_$target failed; the end of $logs/$target.log:"
  tail -n 60 "$logs/$target.log"
done
[ ${#failed[@]} -eq 0 ]
