#include "omnisteer/sweep/sweep_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <iterator>

#include <fmt/format.h>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/sweep/results_dir.h"
#include "omnisteer/sweep/variants.h"

namespace omnisteer::sweep {

namespace fs = std::filesystem;

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

int EnvInt(std::initializer_list<const char*> names, int fallback) {
  for (const char* name : names) {
    if (const char* v = std::getenv(name); v != nullptr && *v != '\0') return std::atoi(v);
  }
  return fallback;
}

}  // namespace

bool LaunchedByMpi() {
  return EnvInt({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}, -1) >= 1 ||
         std::getenv("PMIX_RANK") != nullptr;
}

int MpiRankFromEnvironment() {
  return EnvInt({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}, 0);
}

int LocalProcessesFromEnvironment() {
  return std::max(1, EnvInt({"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"}, 1));
}

int DefaultJobs(int jobs, int local_processes) {
  if (jobs > 0) return jobs;
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, hw / std::max(1, local_processes));
}

double SweepStats::Overhead() const {
  if (wall_s <= 0.0 || workers <= 0 || ran == 0) return 0.0;
  return 1.0 - simulation_s / (workers * wall_s);
}

double SweepStats::CpuShare() const {
  if (wall_s <= 0.0 || workers <= 0 || ran == 0) return 0.0;
  return cpu_s / (workers * wall_s);
}

double SweepStats::BusyShare() const {
  if (wall_s <= 0.0 || workers <= 0 || ran == 0) return 0.0;
  return run_s / (workers * wall_s);
}

double SweepStats::CpuWhileRunning() const {
  if (run_s <= 0.0 || ran == 0) return 0.0;
  return cpu_s / run_s;
}

std::string SweepStats::CoreShareCause() const {
  constexpr double kLow = 0.8;
  if (ran == 0 || CpuShare() >= kLow) return {};
  if (CpuWhileRunning() < kLow) {
    return fmt::format(
        "the runs had {:.0f} % of a core while running: other programs, or more workers than "
        "cores, took the rest; the figures above are low",
        100.0 * CpuWhileRunning());
  }
  if (ran < workers) {
    return fmt::format("the workers waited for work {:.0f} % of the time: {} run{} for {} workers",
                       100.0 * (1.0 - BusyShare()), ran, ran == 1 ? "" : "s", workers);
  }
  return fmt::format(
      "the workers waited for work {:.0f} % of the time (for the last runs of the sweep, or for "
      "the table to be written)",
      100.0 * (1.0 - BusyShare()));
}

// --- RunWorker ---

RunWorker::RunWorker(const SweepSpec& spec, fs::path dir, std::vector<std::string> summary_columns,
                     VariantRunOptions options)
    : builder_(spec),
      dir_(std::move(dir)),
      summary_columns_(std::move(summary_columns)),
      options_(options) {}

FinishedRun RunWorker::Run(long long run_id) {
  const double t0 = NowSeconds();
  const nlohmann::json record = RunVariant(builder_, run_id, options_);
  WriteRunRecord(dir_, record);
  FinishedRun out;
  out.run_id = run_id;
  out.status = record.at("status").get<std::string>();
  out.row = CsvLine(RecordCells(record, builder_.spec(), summary_columns_));
  if (record.contains("times")) {
    out.simulation_s = record["times"].value("simulation_s", 0.0);
    out.cpu_s = record["times"].value("cpu_s", 0.0);
  }
  out.run_s = NowSeconds() - t0;
  return out;
}

// --- WorkerPool ---

WorkerPool::WorkerPool(int threads, const SweepSpec& spec, const fs::path& dir,
                       const std::vector<std::string>& summary_columns, VariantRunOptions options,
                       Next next, Done done) {
  running_ = threads;
  for (int i = 0; i < threads; ++i) {
    threads_.emplace_back([this, &spec, dir, summary_columns, options, next, done] {
      try {
        RunWorker worker(spec, dir, summary_columns, options);
        while (const std::optional<long long> id = next()) done(worker.Run(*id));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
      running_.fetch_sub(1);
    });
  }
}

WorkerPool::~WorkerPool() {
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void WorkerPool::Join() {
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
  if (error_) std::rethrow_exception(error_);
}

// --- Progress ---

Progress::Progress(std::FILE* stream, bool bar, double interval_s, long long total,
                   long long skipped)
    : stream_(stream),
      bar_(bar),
      interval_s_(bar ? 0.1 : interval_s),
      total_(total),
      skipped_(skipped),
      start_(NowSeconds()) {}

std::string Progress::Line(long long done_now, long long failed) const {
  const double elapsed = NowSeconds() - start_;
  const long long done = skipped_ + done_now;
  const double rate = elapsed > 0 ? static_cast<double>(done_now) / elapsed : 0.0;
  const long long left = total_ - done;
  std::string eta = "--";
  if (rate > 0) {
    const long long s = std::llround(static_cast<double>(left) / rate);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
    eta = buf;
  }
  const double pct = total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  char text[256];
  if (bar_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * pct / 100.0);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::snprintf(text, sizeof text, "\r[%s] %lld/%lld %5.1f%%  %.2f runs/s  %s left  %lld failed\x1b[K",
                  bar.c_str(), done, total_, pct, rate, eta.c_str(), failed);
  } else {
    std::snprintf(text, sizeof text,
                  "sweep: %lld/%lld runs (%.1f%%), %.2f runs/s, %s left, %lld failed\n", done,
                  total_, pct, rate, eta.c_str(), failed);
  }
  return text;
}

void Progress::Update(long long done_now, long long failed, bool force) {
  const double now = NowSeconds();
  if (!force && now - last_ < interval_s_) return;
  last_ = now;
  std::fputs(Line(done_now, failed).c_str(), stream_);
  std::fflush(stream_);
}

void Progress::End(long long done_now, long long failed) {
  Update(done_now, failed, true);
  if (bar_) std::fputc('\n', stream_);
  std::fflush(stream_);
}

// --- SweepSession ---

SweepSession::SweepSession(const SweepSpec& spec, fs::path dir, const SweepOptions& options)
    : dir_(std::move(dir)), options_(options) {
  if (!spec.variations.empty()) {
    std::vector<Problem> problems = CheckVariationKeys(spec);
    if (!problems.empty()) throw InputError(std::move(problems));
  }
  const VariantBuilder builder(spec);
  columns_ = SummaryColumns(builder.closed_loop());
  header_ = TableHeader(spec, columns_);
  total_ = RunCount(spec);
  OpenResultsDir(dir_, SweepFingerprint(spec), total_, header_, "-o", spec.name, spec.file);
  std::map<long long, nlohmann::json> done = LoadRunRecords(dir_, total_);
  for (auto it = done.begin(); it != done.end();) {
    // A record this program did not write as it stands (edited or damaged, such as
    // {"run_id": 5, "status": 7}) is run again, as a record cut short is, instead of ending the
    // resume on a JSON type error.
    const nlohmann::json& record = it->second;
    const auto status = record.find("status");
    std::string row;
    bool usable = status != record.end() && status->is_string();
    if (usable) {
      try {
        row = CsvLine(RecordCells(record, spec, columns_));
      } catch (const nlohmann::json::exception&) {
        usable = false;
      }
    }
    if (!usable || options.retry.count(status->get<std::string>()) > 0) {
      it = done.erase(it);
      continue;
    }
    rows_[it->first] = std::move(row);
    ++by_status_[status->get<std::string>()];
    ++it;
  }
  skipped_ = static_cast<long long>(done.size());
  todo_.reserve(static_cast<std::size_t>(total_ - skipped_));
  for (long long id = 0; id < total_; ++id) {
    if (done.find(id) == done.end()) todo_.push_back(id);
  }
  start_ = NowSeconds();
  last_table_ = start_;
  if (options.progress) {
    progress_ = std::make_unique<Progress>(options.progress_stream, options.progress_bar,
                                           options.progress_interval_s, total_, skipped_);
  }
}

std::optional<long long> SweepSession::Next() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (next_ >= todo_.size()) return std::nullopt;
  return todo_[next_++];
}

void SweepSession::Finish(FinishedRun run) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (rows_.find(run.run_id) != rows_.end()) return;  // reported twice: keep the first
  ++by_status_[run.status];
  if (run.status != "passed") ++failed_now_;
  ++ran_;
  simulation_s_ += run.simulation_s;
  run_s_ += run.run_s;
  cpu_s_ += run.cpu_s;
  rows_[run.run_id] = std::move(run.row);
}

bool SweepSession::AllFinished() {
  const std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<long long>(rows_.size()) >= total_;
}

void SweepSession::WriteTableLocked() {
  const double t0 = NowSeconds();
  WriteResultsTable(dir_, header_, rows_);
  const double t1 = NowSeconds();
  table_cost_ = t1 - t0;
  last_table_ = t1;
}

void SweepSession::Tick() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (progress_) progress_->Update(ran_, failed_now_);
  // the table every 10 s, less often when it is large (at most ~5 % of the time spent on it)
  if (NowSeconds() - last_table_ > std::max(10.0, 20.0 * table_cost_)) WriteTableLocked();
}

SweepStats SweepSession::Close(int workers) {
  const std::lock_guard<std::mutex> lock(mutex_);
  WriteTableLocked();
  if (progress_) progress_->End(ran_, failed_now_);
  SweepStats s;
  s.total = total_;
  s.skipped = skipped_;
  s.ran = ran_;
  s.by_status = by_status_;
  s.wall_s = NowSeconds() - start_;
  s.simulation_s = simulation_s_;
  s.run_s = run_s_;
  s.cpu_s = cpu_s_;
  s.workers = workers;
  return s;
}

SweepStats RunSweep(const SweepSpec& spec, const fs::path& dir, const SweepOptions& options) {
  SweepSession session(spec, dir, options);
  const int jobs = DefaultJobs(options.jobs, 1);
  VariantRunOptions run_options;
  run_options.wall_time_limit = options.run_time_limit;
  WorkerPool pool(
      jobs, spec, dir, session.summary_columns(), run_options, [&session] { return session.Next(); },
      [&session](FinishedRun run) { session.Finish(std::move(run)); });
  while (pool.Running()) {
    session.Tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  pool.Join();
  return session.Close(jobs);
}

}  // namespace omnisteer::sweep
