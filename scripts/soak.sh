#!/usr/bin/env bash
# Soak: runs a derailment-limit sweep with -j 2 for SECONDS (default 600) while recording the
# resident memory of the sweep process and its children (VmRSS from /proc/PID/status) every
# INTERVAL_S seconds into a CSV, then reports the RSS at the start, after the warm-up (WARMUP_S,
# default 120 s: the first runs fill caches, the allocator's arenas and the thread pools) and at
# the end. Fails if the RSS grew by more than BOUND_MB (default 20) from the warm-up to the end,
# or if the sweep exited with an error. Not part of CI (10 minutes of both cores).
# Usage: bash scripts/soak.sh [SECONDS] [STUDY] [BOUND_MB]
#   env: WARMUP_S (120), INTERVAL_S (5), SOAK_CSV (build/soak_rss.csv), QUAKERAIL (build/quakerail)
# The study by default is cases/studies/soak_single_car.yaml (short single-car runs).
set -euo pipefail
cd "$(dirname "$0")/.."
duration="${1:-600}"
study="${2:-cases/studies/soak_single_car.yaml}"
bound_mb="${3:-20}"
warmup="${WARMUP_S:-120}"
interval="${INTERVAL_S:-5}"
csv="${SOAK_CSV:-build/soak_rss.csv}"
exe="${QUAKERAIL:-build/quakerail}"
[ -x "$exe" ] || { echo "soak: $exe not found (bash scripts/setup.sh builds it)" >&2; exit 2; }

out="$(mktemp -d /tmp/quakerail-soak.XXXXXX)"
trap 'rm -rf "$out"' EXIT

# RSS [kB] of a process and all its descendants.
rss_tree() {
  local pid="$1" total=0 kb child
  kb=$(awk '/^VmRSS:/{print $2}' "/proc/$pid/status" 2>/dev/null || echo 0)
  total=$((total + ${kb:-0}))
  for child in $(ps -o pid= --ppid "$pid" 2>/dev/null); do
    total=$((total + $(rss_tree "$child")))
  done
  echo "$total"
}

"$exe" sweep "$study" -o "$out/sweep" -j 2 -q >"$out/sweep.log" 2>&1 &
pid=$!
t0=$(date +%s)
mkdir -p "$(dirname "$csv")"
echo "t_s,rss_kB,runs_done" >"$csv"
ended_early=0
while true; do
  elapsed=$(($(date +%s) - t0))
  if ! kill -0 "$pid" 2>/dev/null; then ended_early=1; break; fi
  runs=0
  [ -f "$out/sweep/runs.jsonl" ] && runs=$(wc -l <"$out/sweep/runs.jsonl")
  echo "$elapsed,$(rss_tree "$pid"),$runs" >>"$csv"
  [ "$elapsed" -ge "$duration" ] && break
  sleep "$interval"
done
rc=0
if [ $ended_early -eq 1 ]; then
  wait "$pid" || rc=$?
  echo "soak: the sweep ended by itself after $elapsed s (exit $rc); give a longer study for a full soak"
else
  kill -TERM "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
fi

# Start, after warm-up, end, peak; growth from warm-up to end.
read -r start warm end peak runs n < <(awk -F, -v w="$warmup" 'NR > 1 {
    if (!s) s = $2; if (!wr && $1 >= w) wr = $2; e = $2; if ($2 > p) p = $2; r = $3; n++ }
  END { if (!wr) wr = e; print s, wr, e, p, r, n }' "$csv")
growth_kb=$((end - warm))
echo "soak: $n samples over $elapsed s, $runs runs finished ($study, -j 2); CSV: $csv"
echo "soak: RSS start $((start / 1024)) MB, after ${warmup} s warm-up $((warm / 1024)) MB, end $((end / 1024)) MB, peak $((peak / 1024)) MB"
echo "soak: growth after warm-up $((growth_kb / 1024)) MB ($growth_kb kB); bound $bound_mb MB"
if [ $rc -ne 0 ]; then tail -20 "$out/sweep.log"; exit 1; fi
if [ "$growth_kb" -gt $((bound_mb * 1024)) ]; then
  echo "soak: FAILED: memory grew by more than $bound_mb MB after the warm-up"
  exit 1
fi
echo "soak: ok"
