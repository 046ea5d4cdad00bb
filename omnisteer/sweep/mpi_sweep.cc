#include "omnisteer/sweep/mpi_sweep.h"

#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::sweep {

namespace fs = std::filesystem;

namespace {

constexpr int kTagRequest = 1;  // worker -> 0: finished rows, ids wanted, or done
constexpr int kTagReply = 2;    // 0 -> worker: ids (an empty list: no more work)

void Check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI call failed: ") + what);
}

void SendText(const std::string& text, int dest, int tag) {
  Check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD),
        "MPI_Send");
}

// a message waiting from `source` (MPI_ANY_SOURCE) with `tag`, received; nullopt when none
bool TryReceive(int source, int tag, std::string* text, int* from) {
  int flag = 0;
  MPI_Status status;
  Check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
  if (flag == 0) return false;
  int count = 0;
  Check(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
  text->assign(static_cast<std::size_t>(count), '\0');
  Check(MPI_Recv(text->data(), count, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  if (from != nullptr) *from = status.MPI_SOURCE;
  return true;
}

nlohmann::json ToJson(const FinishedRun& r) {
  return {{"id", r.run_id}, {"status", r.status}, {"row", r.row}, {"sim", r.simulation_s},
          {"run", r.run_s},    {"cpu", r.cpu_s}};
}

FinishedRun FromJson(const nlohmann::json& j) {
  FinishedRun r;
  r.run_id = j.at("id").get<long long>();
  r.status = j.at("status").get<std::string>();
  r.row = j.at("row").get<std::string>();
  r.simulation_s = j.at("sim").get<double>();
  r.run_s = j.at("run").get<double>();
  r.cpu_s = j.at("cpu").get<double>();
  return r;
}

void Idle() { std::this_thread::sleep_for(std::chrono::milliseconds(1)); }

// rank 0: the session, local workers, and the requests of the other ranks
SweepStats RunRoot(SweepSession& session, const SweepSpec& spec, const fs::path& dir,
                   const SweepOptions& options, int size, int jobs) {
  VariantRunOptions run_options;
  run_options.wall_time_limit = options.run_time_limit;
  WorkerPool pool(
      jobs, spec, dir, session.summary_columns(), run_options, [&session] { return session.Next(); },
      [&session](FinishedRun run) { session.Finish(std::move(run)); });
  int remote_done = 0;
  int workers = jobs;
  std::string text;
  int from = 0;
  while (remote_done < size - 1 || pool.Running()) {
    bool busy = false;
    while (TryReceive(MPI_ANY_SOURCE, kTagRequest, &text, &from)) {
      busy = true;
      const nlohmann::json m = nlohmann::json::parse(text);
      for (const nlohmann::json& r : m.at("results")) session.Finish(FromJson(r));
      workers += m.value("threads", 0);
      if (m.value("done", false)) {
        ++remote_done;
        continue;
      }
      nlohmann::json ids = nlohmann::json::array();
      for (int i = 0; i < m.value("want", 0); ++i) {
        const std::optional<long long> id = session.Next();
        if (!id) break;
        ids.push_back(*id);
      }
      SendText(nlohmann::json{{"ids", ids}}.dump(), from, kTagReply);
    }
    session.Tick();
    if (!busy) Idle();
  }
  pool.Join();
  return session.Close(workers);
}

// a worker rank: threads take ids from a local queue that the main thread keeps filled
SweepStats RunWorkerRank(const SweepSpec& spec, const fs::path& dir,
                         const std::vector<std::string>& columns, const SweepOptions& options,
                         int jobs) {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<long long> queue;
  std::vector<FinishedRun> finished;
  bool no_more = false;
  int in_flight = 0;
  SweepStats stats;

  VariantRunOptions run_options;
  run_options.wall_time_limit = options.run_time_limit;
  WorkerPool pool(
      jobs, spec, dir, columns, run_options,
      [&]() -> std::optional<long long> {
        std::unique_lock<std::mutex> lock(mutex);
        ready.wait(lock, [&] { return !queue.empty() || no_more; });
        if (queue.empty()) return std::nullopt;
        const long long id = queue.front();
        queue.pop_front();
        ++in_flight;
        return id;
      },
      [&](FinishedRun run) {
        const std::lock_guard<std::mutex> lock(mutex);
        --in_flight;
        finished.push_back(std::move(run));
      });

  const int hold = jobs + 1;  // one queued ahead per rank hides the request latency
  bool outstanding = false;
  int asked = 0;  // ids wanted by the outstanding request
  bool first = true;
  std::string text;
  const double start = NowSeconds();
  while (true) {
    bool busy = false;
    if (outstanding && TryReceive(0, kTagReply, &text, nullptr)) {
      busy = true;
      outstanding = false;
      const nlohmann::json m = nlohmann::json::parse(text);
      const std::lock_guard<std::mutex> lock(mutex);
      if (m.at("ids").empty() && asked > 0) no_more = true;  // rank 0 has nothing left
      for (const nlohmann::json& id : m.at("ids")) queue.push_back(id.get<long long>());
      ready.notify_all();
    }
    if (!outstanding) {
      nlohmann::json m;
      m["results"] = nlohmann::json::array();
      // moves the runs finished so far into the message and the statistics (mutex held)
      auto collect = [&] {
        for (const FinishedRun& r : finished) {
          m["results"].push_back(ToJson(r));
          ++stats.ran;
          stats.simulation_s += r.simulation_s;
          stats.run_s += r.run_s;
          ++stats.by_status[r.status];
        }
        finished.clear();
      };
      bool done = false;
      int want = 0;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        collect();
        const int held = static_cast<int>(queue.size()) + in_flight;
        want = no_more ? 0 : hold - held;
        // (a pool whose threads stopped on an error is done too: Join rethrows it)
        done = (no_more && held == 0) || !pool.Running();
      }
      if (done) {
        pool.Join();  // the threads have ended; collect what they finished last
        const std::lock_guard<std::mutex> lock(mutex);
        collect();
      }
      if (done || want > 0 || !m["results"].empty()) {
        m["want"] = want;
        m["done"] = done;
        m["threads"] = first ? jobs : 0;
        first = false;
        SendText(m.dump(), 0, kTagRequest);
        busy = true;
        if (done) break;
        outstanding = true;
        asked = want;
      }
    }
    if (!busy) Idle();
  }
  {
    const std::lock_guard<std::mutex> lock(mutex);
    no_more = true;
    ready.notify_all();
  }
  pool.Join();
  stats.wall_s = NowSeconds() - start;
  stats.workers = jobs;
  return stats;
}

struct MpiScope {
  MpiScope() {
    int provided = 0;
    Check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("the MPI library does not support MPI_THREAD_FUNNELED");
    }
  }
  ~MpiScope() { MPI_Finalize(); }
  MpiScope(const MpiScope&) = delete;
  MpiScope& operator=(const MpiScope&) = delete;
};

// rank 0 prints the message, every rank waits for that, then all throw (MpiScope finalises)
[[noreturn]] void Reject(int rank, const std::string& message) {
  if (rank == 0) {
    std::fprintf(stderr, "error: %s\n", message.c_str());
    std::fflush(stderr);
  }
  Check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
  throw SweepRejectedOverMpi(message);
}

}  // namespace

void RejectSweepOverMpi(const std::string& message) {
  const MpiScope mpi;
  int rank = 0;
  Check(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "MPI_Comm_rank");
  Reject(rank, message);
}

MpiSweepResult RunSweepOverMpi(const SweepSpec& spec, const fs::path& dir,
                               const SweepOptions& options) {
  const MpiScope mpi;
  MpiSweepResult result;
  Check(MPI_Comm_rank(MPI_COMM_WORLD, &result.rank), "MPI_Comm_rank");
  Check(MPI_Comm_size(MPI_COMM_WORLD, &result.size), "MPI_Comm_size");
  const int jobs = DefaultJobs(options.jobs, LocalProcessesFromEnvironment());

  // rank 0 checks the sweep and opens DIR; every rank learns whether that worked
  std::unique_ptr<SweepSession> session;
  std::string error;
  if (result.rank == 0) {
    try {
      SweepOptions root_options = options;
      session = std::make_unique<SweepSession>(spec, dir, root_options);
    } catch (const InputError& e) {
      error = e.what();
    } catch (const OutputError& e) {
      error = std::string("cannot write the output: ") + e.what();
    }
  }
  int failed = error.empty() ? 0 : 1;
  Check(MPI_Bcast(&failed, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  if (failed != 0) Reject(result.rank, error);

  // DIR must be shared: every rank sees the manifest rank 0 wrote
  int sees = fs::exists(dir / "sweep.json") ? 1 : 0;
  int all_see = 0;
  Check(MPI_Allreduce(&sees, &all_see, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
  if (all_see == 0) {
    Reject(result.rank, "-o: " + dir.string() +
                            " is not seen by every rank: the output directory must be on a "
                            "filesystem shared by all nodes");
  }

  try {
    if (result.rank == 0) {
      result.stats = RunRoot(*session, spec, dir, options, result.size, jobs);
    } else {
      const VariantBuilder builder(spec);
      const std::vector<std::string> columns = SummaryColumns(builder.closed_loop());
      result.stats = RunWorkerRank(spec, dir, columns, options, jobs);
    }
  } catch (const std::exception& e) {
    // the other ranks would wait for this one forever: end the job (finished runs are on disk)
    std::fprintf(stderr, "error on rank %d: %s\n", result.rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  Check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
  return result;
}

}  // namespace omnisteer::sweep
