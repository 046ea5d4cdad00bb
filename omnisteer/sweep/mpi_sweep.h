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
#include <stdexcept>
#include <string>

#include "omnisteer/sweep/sweep_runner.h"

namespace omnisteer::sweep {

/// What one rank did.
struct MpiSweepResult {
  int rank = 0;
  int size = 1;
  SweepStats stats;  ///< the whole sweep's figures on rank 0; this rank's runs elsewhere
};

/// Thrown on every rank once rank 0 has written why the sweep was rejected to stderr and all
/// ranks have met after it: the caller exits with the bad-input code and prints nothing more.
/// (mpirun ends the whole job when the first rank exits with a non-zero code, so a rank that
/// left early could cut rank 0 off before it printed the message.)
struct SweepRejectedOverMpi : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// For a sweep that every rank has already found unusable (e.g. its file does not read):
/// initialises MPI, writes `message` as "error: …" on rank 0, waits for every rank, finalises
/// MPI and throws SweepRejectedOverMpi. `message` is only used on rank 0.
[[noreturn]] void RejectSweepOverMpi(const std::string& message);

/// Initialises MPI, runs the sweep over all ranks and finalises MPI. `options.jobs` = 0 gives
/// hardware_concurrency / (ranks on this node) threads per rank. Throws SweepRejectedOverMpi on
/// every rank when rank 0 rejects the sweep or DIR, after rank 0 has printed why.
[[nodiscard]] MpiSweepResult RunSweepOverMpi(const SweepSpec& spec, const std::filesystem::path& dir,
                                             const SweepOptions& options);

}  // namespace omnisteer::sweep
