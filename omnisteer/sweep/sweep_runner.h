#pragma once
/// @file
/// Running a sweep: a session that hands out the run ids still to do and collects the finished
/// rows (on the only process, or on MPI rank 0), a pool of worker threads that each build, run
/// and record runs, and the progress display.
///
/// Work is handed out dynamically, one run id at a time in ascending order, to whichever thread
/// (or rank, mpi_sweep.h) asks next: runs differ in length (a fault ends a run early), so a
/// static split would leave workers idle. Every worker writes its record file itself as soon as
/// a run ends (results_dir.h), so a killed worker loses only the runs it had in flight; the
/// table is rebuilt by the session periodically and at the end. Results do not depend on which
/// worker ran what: a run is a pure function of the sweep and its id.

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "omnisteer/sweep/variant_run.h"

namespace omnisteer::sweep {

/// Options of `omnisteer sweep`.
struct SweepOptions {
  int jobs = 0;                  ///< worker threads of this process; 0: hardware_concurrency
  double run_time_limit = 0.0;   ///< wall-clock limit per run [s]; 0: none
  bool progress = true;          ///< report progress on `progress_stream`
  bool progress_bar = false;     ///< a redrawn bar (a terminal) instead of plain lines
  double progress_interval_s = 5.0;  ///< between plain progress lines
  std::FILE* progress_stream = stderr;
  /// Statuses whose recorded runs are run again on resume (e.g. time_limit, error); the others
  /// are kept.
  std::set<std::string> retry;
};

/// What a worker reports for one finished run.
struct FinishedRun {
  long long run_id = 0;
  std::string status;
  std::string row;            ///< the CSV line of results.csv
  double simulation_s = 0.0;  ///< wall time inside the simulation loop
  double run_s = 0.0;         ///< wall time of the whole run in the worker (build, run, record)
  double cpu_s = 0.0;         ///< CPU time of the run (build and simulation)
};

/// How a sweep went.
struct SweepStats {
  long long total = 0;    ///< runs of the sweep
  long long skipped = 0;  ///< found finished in DIR (resume)
  long long ran = 0;      ///< run now
  std::map<std::string, long long> by_status;  ///< over every row of the table
  double wall_s = 0.0;          ///< of this invocation
  double simulation_s = 0.0;    ///< summed over the runs done now
  double run_s = 0.0;           ///< summed over the runs done now
  double cpu_s = 0.0;           ///< CPU time, summed over the runs done now
  int workers = 0;              ///< worker threads over all processes
  [[nodiscard]] double RunsPerSecond() const { return wall_s > 0 ? static_cast<double>(ran) / wall_s : 0.0; }
  /// 1 − simulation time / (workers × wall time): everything outside the simulation loops.
  [[nodiscard]] double Overhead() const;
  /// CPU time of the runs / (workers × wall time): well below 1 when other programs took the
  /// cores, and then the wall-clock figures say little about the sweep.
  [[nodiscard]] double CpuShare() const;
  /// Time the workers had a run / (workers × wall time): below 1 when they waited for work.
  [[nodiscard]] double BusyShare() const;
  /// CPU time of the runs / their wall time: below 1 when the runs waited for a core.
  [[nodiscard]] double CpuWhileRunning() const;
  /// Why the workers had less than 80 % of their cores (empty when they had more): the runs
  /// waited for a core (other programs, or more workers than cores), or the workers waited for
  /// work (fewer runs than workers, the last runs of the sweep).
  [[nodiscard]] std::string CoreShareCause() const;
};

/// Builds, runs and records runs; one per worker thread.
class RunWorker {
 public:
  RunWorker(const SweepSpec& spec, std::filesystem::path dir,
            std::vector<std::string> summary_columns, VariantRunOptions options);
  /// Runs `run_id`, writes its record file and returns its row.
  [[nodiscard]] FinishedRun Run(long long run_id);

 private:
  VariantBuilder builder_;
  std::filesystem::path dir_;
  std::vector<std::string> summary_columns_;
  VariantRunOptions options_;
};

/// Threads that take run ids from `next` until it returns nullopt and pass each finished run to
/// `done` (both must be thread-safe).
class WorkerPool {
 public:
  using Next = std::function<std::optional<long long>()>;
  using Done = std::function<void(FinishedRun)>;
  WorkerPool(int threads, const SweepSpec& spec, const std::filesystem::path& dir,
             const std::vector<std::string>& summary_columns, VariantRunOptions options, Next next,
             Done done);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  /// Waits for every thread; rethrows the first exception a worker raised.
  void Join();
  /// True while any thread is still taking runs.
  [[nodiscard]] bool Running() const { return running_.load() > 0; }

 private:
  std::atomic<int> running_{0};
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::exception_ptr error_;
};

/// The progress display: a bar redrawn in place, or plain lines every `interval_s`.
class Progress {
 public:
  Progress(std::FILE* stream, bool bar, double interval_s, long long total, long long skipped);
  /// Called often; draws when due (`force`: now).
  void Update(long long done_now, long long failed, bool force = false);
  /// The last update and a line break after a bar.
  void End(long long done_now, long long failed);

 private:
  std::string Line(long long done_now, long long failed) const;
  std::FILE* stream_;
  bool bar_;
  double interval_s_;
  long long total_;
  long long skipped_;
  double start_;
  double last_ = -1e300;
};

/// The runs of one sweep into one directory: checks the keys, opens (or resumes) DIR, hands
/// out the ids still to do and keeps the table. Thread-safe except Tick and Close.
class SweepSession {
 public:
  /// Throws InputError for a bad sweep (a key not in the scenario) or a DIR of another sweep.
  SweepSession(const SweepSpec& spec, std::filesystem::path dir, const SweepOptions& options);

  [[nodiscard]] std::optional<long long> Next();
  void Finish(FinishedRun run);
  /// Progress and the periodic table; call from one thread.
  void Tick();
  /// The final table and progress; returns the figures (`workers` for Overhead()).
  SweepStats Close(int workers);

  [[nodiscard]] long long total() const { return total_; }
  [[nodiscard]] long long skipped() const { return skipped_; }
  [[nodiscard]] bool AllFinished();
  [[nodiscard]] const std::vector<std::string>& summary_columns() const { return columns_; }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  void WriteTableLocked();
  std::filesystem::path dir_;
  SweepOptions options_;
  std::vector<std::string> columns_;
  std::vector<std::string> header_;
  long long total_ = 0;
  long long skipped_ = 0;
  std::mutex mutex_;
  std::vector<long long> todo_;
  std::size_t next_ = 0;
  std::map<long long, std::string> rows_;
  std::map<std::string, long long> by_status_;
  long long ran_ = 0;
  long long failed_now_ = 0;
  double simulation_s_ = 0.0;
  double run_s_ = 0.0;
  double cpu_s_ = 0.0;
  double start_ = 0.0;
  double last_table_ = 0.0;
  double table_cost_ = 0.0;
  std::unique_ptr<Progress> progress_;
};

/// Monotonic seconds.
[[nodiscard]] double NowSeconds();

/// The whole sweep in this process with `options.jobs` threads.
SweepStats RunSweep(const SweepSpec& spec, const std::filesystem::path& dir,
                    const SweepOptions& options);

/// True when an MPI launcher started this process (OpenMPI's OMPI_COMM_WORLD_SIZE, or PMI/PMIx).
[[nodiscard]] bool LaunchedByMpi();

/// The rank in MPI_COMM_WORLD from the launcher's environment (0 when not launched by MPI).
[[nodiscard]] int MpiRankFromEnvironment();

/// Processes on this node from the launcher's environment (1 when not launched by MPI).
[[nodiscard]] int LocalProcessesFromEnvironment();

/// Worker threads for a process: `jobs` when > 0, else hardware_concurrency / `local_processes`
/// (at least 1).
[[nodiscard]] int DefaultJobs(int jobs, int local_processes);

}  // namespace omnisteer::sweep
