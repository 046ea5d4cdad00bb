#pragma once
// Cycles and instructions of the calling thread from the processor's own counters (Linux perf
// events, user space only), so that a figure can be compared across periods in which a shared
// machine runs at different clock rates. Where the kernel gives no counters (not Linux, no
// PMU in a virtual machine, perf_event_paranoid), `available()` is false and nothing is
// reported.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#if defined(__linux__)
#include <linux/perf_event.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace omnisteer::bench {

class HardwareCounters {
 public:
  HardwareCounters() {
#if defined(__linux__)
    cycles_fd_ = Open(PERF_COUNT_HW_CPU_CYCLES, -1);
    if (cycles_fd_ >= 0) instructions_fd_ = Open(PERF_COUNT_HW_INSTRUCTIONS, cycles_fd_);
    if (instructions_fd_ < 0) Close();
#endif
  }
  ~HardwareCounters() { Close(); }
  HardwareCounters(const HardwareCounters&) = delete;
  HardwareCounters& operator=(const HardwareCounters&) = delete;

  [[nodiscard]] bool available() const { return cycles_fd_ >= 0; }

  /// Counts from zero until `Stop`.
  void Start() {
#if defined(__linux__)
    if (!available()) return;
    ioctl(cycles_fd_, PERF_EVENT_IOC_RESET, PERF_IOC_FLAG_GROUP);
    ioctl(cycles_fd_, PERF_EVENT_IOC_ENABLE, PERF_IOC_FLAG_GROUP);
#endif
  }
  void Stop() {
#if defined(__linux__)
    if (!available()) return;
    ioctl(cycles_fd_, PERF_EVENT_IOC_DISABLE, PERF_IOC_FLAG_GROUP);
    std::uint64_t values[3] = {0, 0, 0};  // PERF_FORMAT_GROUP: count, then the two values
    if (read(cycles_fd_, values, sizeof values) == static_cast<ssize_t>(sizeof values) &&
        values[0] == 2) {
      cycles_ += static_cast<double>(values[1]);
      instructions_ += static_cast<double>(values[2]);
    }
#endif
  }

  /// Adds `cycles_per_<what>` and `instructions_per_<what>` over `count` units (steps).
  void Report(benchmark::State& state, double count, const std::string& what) const {
    if (!available() || !(count > 0.0) || cycles_ <= 0.0) return;
    state.counters["cycles_per_" + what] = cycles_ / count;
    state.counters["instructions_per_" + what] = instructions_ / count;
  }

 private:
#if defined(__linux__)
  static int Open(std::uint64_t config, int group_fd) {
    perf_event_attr attr{};
    attr.size = sizeof attr;
    attr.type = PERF_TYPE_HARDWARE;
    attr.config = config;
    if (group_fd < 0) attr.disabled = 1;  // the group starts and stops with its leader
    attr.exclude_kernel = 1;
    attr.exclude_hv = 1;
    attr.read_format = PERF_FORMAT_GROUP;
    return static_cast<int>(syscall(SYS_perf_event_open, &attr, 0, -1, group_fd, 0));
  }
#endif
  void Close() {
#if defined(__linux__)
    if (instructions_fd_ >= 0) close(instructions_fd_);
    if (cycles_fd_ >= 0) close(cycles_fd_);
#endif
    cycles_fd_ = instructions_fd_ = -1;
  }

  int cycles_fd_ = -1;
  int instructions_fd_ = -1;
  double cycles_ = 0.0;
  double instructions_ = 0.0;
};

}  // namespace omnisteer::bench
