#pragma once
/// @file
/// A sweep over MPI ranks (`mpirun -np N omnisteer sweep …`), built when CMake finds MPI
/// (target omnisteer_sweep_mpi, used by the tool; not part of the installed library).
///
/// Rank 0 holds the SweepSession (sweep_runner.h): it checks the sweep, opens or resumes DIR,
/// and hands out run ids on request; every rank (rank 0 included) runs worker threads. A worker
/// rank's main thread keeps `threads + 1` ids at hand (one queued ahead, so the request latency
/// is hidden), asking rank 0 for more together with the rows of the runs it finished; the
/// worker threads write each record file themselves (DIR must be on a filesystem every rank
/// sees: checked at the start). Only the main threads call MPI (MPI_THREAD_FUNNELED), and they
/// poll (MPI_Iprobe with a 1 ms sleep when idle) instead of blocking in a busy-waiting receive,
/// so an idle main thread takes no core from the simulations.
///
/// The table is the same as with one process: rows are keyed by run id, and a run's result
/// does not depend on the rank or thread that ran it.

#include <filesystem>

#include "omnisteer/sweep/sweep_runner.h"

namespace omnisteer::sweep {

/// What one rank did.
struct MpiSweepResult {
  int rank = 0;
  int size = 1;
  SweepStats stats;  ///< the whole sweep's figures on rank 0; this rank's runs elsewhere
};

/// Initialises MPI, runs the sweep over all ranks and finalises MPI. `options.jobs` = 0 gives
/// hardware_concurrency / (ranks on this node) threads per rank. Throws InputError on every
/// rank when rank 0 rejects the sweep or DIR (the message only on rank 0; `InputError` text is
/// empty elsewhere — check MpiRankFromEnvironment() before printing).
[[nodiscard]] MpiSweepResult RunSweepOverMpi(const SweepSpec& spec, const std::filesystem::path& dir,
                                             const SweepOptions& options);

}  // namespace omnisteer::sweep
