#!/usr/bin/env bash
# bench/vcpu_probe.sh [BUILD_DIR]
# Which CPU is fast right now? Times the 1e6-particle density sum (bench_particles, one
# round, 1 thread) pinned to each CPU in turn and prints its ns per pair. On the shared 2-vCPU
# machines of this project one vCPU is often 1.3-1.5x slower than the other, and which one
# changes over time (docs/benchmarks.md, "This machine's two vCPUs"): pin 1-thread benchmarks
# with `taskset -c N` to the fast one, measured just before. About 15 s per CPU.
set -euo pipefail
build="${1:-build-int}"
bench="$build/bench/bench_particles"
if [ ! -x "$bench" ]; then
  echo "vcpu_probe: error: $bench not found (build the bench_particles target first)" >&2
  exit 2
fi
cpus=$(nproc)
for ((c = 0; c < cpus; ++c)); do
  ns=$(taskset -c "$c" env OMP_WAIT_POLICY=passive "$bench" --interleaved=1 --only=DensitySum 2>/dev/null |
       awk -F'|' '$3 ~ /1e\+06/ && $4 ~ /21/ && $5 ~ /^ *1 *$/ {gsub(/ /, "", $6); print $6}')
  echo "cpu $c: density sum at 1e6 particles, ~21 neighbours, 1 thread: ${ns:-?} ns per pair"
done
