// `mpirun -np 2 omnisteer sweep …` gives the table of one process, cell for cell (the runs spread
// over two ranks, per-run seeds from the run id). Built when CMake finds MPI; run as root in CI,
// hence --allow-run-as-root, and --oversubscribe for machines with fewer cores than ranks.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "omnisteer/core/test/file_text.h"
#include "tests/integration/cli_runner.h"

extern char** environ;

namespace {

using omnisteer::test_support::ReadText;

namespace fs = std::filesystem;

std::size_t CountLines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

omnisteer::cli_test::Result RunMpi(int ranks, const std::string& args) {
  // shared memory between the ranks without the cross-memory-attach syscall, which containers
  // often forbid
  const std::string cmd = std::string("OMPI_MCA_btl_vader_single_copy_mechanism=none ") +
                          OMNISTEER_MPIEXEC + " --allow-run-as-root --oversubscribe -np " +
                          std::to_string(ranks) + " " + OMNISTEER_CLI + " " + args + " 2>&1";
  omnisteer::cli_test::Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(SweepMpiTest, TwoRanksGiveTheTableOfOneProcessCellForCell) {
  const fs::path one = omnisteer::cli_test::TempDir("sweep_mpi", "one_process");
  const fs::path two = omnisteer::cli_test::TempDir("sweep_mpi", "two_ranks");
  const std::string sweep = "tests/integration/sweeps/resume.yaml";
  const auto r1 = omnisteer::cli_test::RunCli("sweep " + sweep + " -o " + one.string() + " -q --jobs 1");
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  const auto r2 = RunMpi(2, "sweep " + sweep + " -o " + two.string() + " --progress lines");
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_NE(r2.output.find("(2 processes)"), std::string::npos) << r2.output;
  const std::string a = ReadText(one / "results.csv");
  const std::string b = ReadText(two / "results.csv");
  EXPECT_EQ(CountLines(b), 41u);
  EXPECT_EQ(a, b);
  // the first rows of the failing-variant sweep too (bad_variant rows from either rank)
  const fs::path small1 = omnisteer::cli_test::TempDir("sweep_mpi", "small_one");
  const fs::path small2 = omnisteer::cli_test::TempDir("sweep_mpi", "small_two");
  ASSERT_EQ(omnisteer::cli_test::RunCli("sweep tests/integration/sweeps/small.yaml -q -o " +
                                        small1.string())
                .exit_code,
            0);
  const auto r3 = RunMpi(2, "sweep tests/integration/sweeps/small.yaml -q -o " + small2.string());
  ASSERT_EQ(r3.exit_code, 0) << r3.output;
  EXPECT_EQ(ReadText(small1 / "results.csv"), ReadText(small2 / "results.csv"));
}

std::size_t RecordCount(const fs::path& dir) {
  std::size_t n = 0;
  if (!fs::exists(dir / "runs")) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "runs")) {
    n += e.is_regular_file() && e.path().extension() == ".json" ? 1 : 0;
  }
  return n;
}

// the pid of the process whose command line names `marker` and whose environment holds `env`
pid_t FindProcess(const std::string& marker, const std::string& env) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmdline = ReadText(e.path() / "cmdline");
    if (cmdline.find("omnisteer") == std::string::npos || cmdline.find(marker) == std::string::npos ||
        cmdline.find("mpirun") != std::string::npos) {
      continue;
    }
    const std::string environ_text = ReadText(e.path() / "environ");
    if (environ_text.find(env) != std::string::npos) return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

TEST(SweepMpiTest, ARankThatDiesLosesOnlyItsRunsInFlight) {
  const fs::path one = omnisteer::cli_test::TempDir("sweep_mpi", "kill_one");
  const fs::path dir = omnisteer::cli_test::TempDir("sweep_mpi", "kill_two");
  const std::string sweep = "tests/integration/sweeps/resume.yaml";
  std::vector<std::string> args{OMNISTEER_MPIEXEC, "--allow-run-as-root", "--oversubscribe",
                                "-np", "2", OMNISTEER_CLI, "sweep", sweep, "-o", dir.string(), "-q"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 1);
  pid_t mpirun = 0;
  ASSERT_EQ(posix_spawn(&mpirun, OMNISTEER_MPIEXEC, nullptr, nullptr, argv.data(), environ), 0);
  // once a few runs are on disk, kill rank 1
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  pid_t rank1 = -1;
  while (std::chrono::steady_clock::now() < deadline) {
    if (RecordCount(dir) >= 6) {
      rank1 = FindProcess(dir.string(), "OMPI_COMM_WORLD_RANK=1");
      if (rank1 > 0) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(rank1, 0) << "rank 1 not found (did the sweep end before?)";
  ASSERT_EQ(kill(rank1, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(mpirun, &status, 0), mpirun);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "mpirun reported success";
  const std::size_t kept = RecordCount(dir);
  EXPECT_GE(kept, 6u);
  EXPECT_LT(kept, 40u) << "the sweep had finished before the kill";

  // the rerun completes the table: that of one process, cell for cell
  const auto r = RunMpi(2, "sweep " + sweep + " -o " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(kept) + " resumed"), std::string::npos) << r.output;
  ASSERT_EQ(omnisteer::cli_test::RunCli("sweep " + sweep + " -q --jobs 1 -o " + one.string()).exit_code, 0);
  EXPECT_EQ(ReadText(one / "results.csv"), ReadText(dir / "results.csv"));
}

TEST(SweepMpiTest, ABadSweepFileIsExitTwoOnEveryRank) {
  const fs::path dir = omnisteer::cli_test::TempDir("sweep_mpi", "bad");
  const auto r = RunMpi(2, "sweep tests/integration/sweeps/unknown_key.yaml -o " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("trajectory.sped_kmh: is not a key of the scenario"), std::string::npos)
      << r.output;
}

}  // namespace
