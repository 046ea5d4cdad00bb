#!/usr/bin/env bash
# Sweep throughput of the default manoeuvre (bench/sweeps/iso3888_2_repeat.yaml, 48 runs) with
# 1 and 2 processes (MPI ranks, one thread each) and with 1 and 2 threads in one process.
# Usage: bench/sweep_throughput.sh [BUILD_DIR]   (default build/default; run from the project root)
# Prints the load average before each measurement: the figures only mean something on an idle
# machine.
set -euo pipefail
build=${1:-build/default}
tool="$build/apps/omnisteer/omnisteer"
sweep=bench/sweeps/iso3888_2_repeat.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
report() {  # label, then the command
  local label=$1; shift
  rm -rf "$out/dir"
  echo "== $label (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
  "$@" "$sweep" -o "$out/dir" --progress none | grep -E "throughput|outside the simulation|CPU time per run"
}
report "1 process, 1 thread" "$tool" sweep --jobs 1
report "1 process, 2 threads" "$tool" sweep --jobs 2
if command -v mpirun > /dev/null; then
  mpi=(mpirun --allow-run-as-root --oversubscribe)
  export OMPI_MCA_btl_vader_single_copy_mechanism=none
  report "1 MPI rank" "${mpi[@]}" -np 1 "$tool" sweep --jobs 1
  report "2 MPI ranks" "${mpi[@]}" -np 2 "$tool" sweep --jobs 1
fi
