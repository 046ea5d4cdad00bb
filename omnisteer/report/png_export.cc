#include "omnisteer/report/png_export.h"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "omnisteer/core/atomic_file.h"

namespace omnisteer::report {

namespace {

namespace fs = std::filesystem;

// a fresh, empty temporary folder that is removed with this object
class TempFolder {
 public:
  explicit TempFolder(const std::string& prefix) {
    std::string pattern = (fs::temp_directory_path() / (prefix + "XXXXXX")).string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary folder " + pattern);
    }
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// starts `args` (no shell) with stdout and stderr into `log`, in its own process group
pid_t StartProcess(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + args.front() + " (fork failed)");
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    const int null_in = open("/dev/null", O_RDONLY);
    if (null_in >= 0) dup2(null_in, 0);
    setpgid(0, 0);  // its own process group, so a timeout ends its helpers too
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// one figure being rendered
struct Job {
  std::string figure;
  std::unique_ptr<TempFolder> profile;
  fs::path tmp;  // Chromium writes here; renamed to out when complete
  fs::path out;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point deadline;
};

bool IsExecutable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0;
}

std::string FileUrl(const fs::path& p) {
  std::string out = "file://";
  for (unsigned char c : fs::absolute(p).lexically_normal().string()) {
    const bool plain =
        std::isalnum(c) != 0 || c == '/' || c == '-' || c == '_' || c == '.' || c == '~';
    if (plain) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789ABCDEF";
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> SweepFigures() { return {"scatter"}; }

std::vector<std::string> MainFigures(const std::string& kind) {
  if (kind == "closed_loop") {
    return {"path",        "path_detail", "deviation",   "speed", "body_angle",   "steering",
            "wheel_speed", "torques",     "wheel_loads", "slip",  "accelerations"};
  }
  return {"path", "path_detail",   "speed",           "wheel_loads",
          "slip", "accelerations", "steering_torque", "drive_torque"};
}

std::optional<fs::path> FindChromium() {
  if (const char* env = std::getenv("OMNISTEER_CHROMIUM"); env != nullptr && *env != '\0') {
    if (IsExecutable(env)) return fs::path(env);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::vector<fs::path> folders;
  for (std::string d; std::getline(dirs, d, ':');) {
    if (!d.empty()) folders.emplace_back(d);
  }
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    for (const fs::path& d : folders) {
      if (IsExecutable(d / name)) return d / name;
    }
  }
  return std::nullopt;
}

std::vector<fs::path> RenderPngs(const fs::path& html, const std::vector<std::string>& figures,
                                 const fs::path& out_dir, const PngOptions& o) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) {
    throw std::runtime_error("cannot create the PNG folder " + out_dir.string() +
                             (ec ? ": " + ec.message() : std::string()));
  }
  const std::size_t parallel = std::max(1, o.parallel);
  std::vector<Job> running;
  // ends every Chromium still running (on an error)
  auto kill_all = [&] {
    for (Job& j : running) {
      int status = 0;
      kill(-j.pid, SIGKILL);
      waitpid(j.pid, &status, 0);
      fs::remove(j.tmp, ec);
    }
    running.clear();
  };
  auto start = [&](const std::string& figure) {
    Job j;
    j.figure = figure;
    j.profile = std::make_unique<TempFolder>("omnisteer_chromium_");
    j.out = fs::absolute(out_dir / (figure + ".png"));
    j.tmp = fs::absolute(out_dir / (figure + ".tmp.png"));
    fs::remove(j.tmp, ec);
    const std::vector<std::string> args = {
        o.chromium.string(),
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-extensions",
        "--hide-scrollbars",
        "--mute-audio",
        "--user-data-dir=" + (j.profile->path() / "profile").string(),
        "--window-size=" + std::to_string(o.width) + "," + std::to_string(o.height),
        "--virtual-time-budget=15000",
        "--screenshot=" + j.tmp.string(),
        FileUrl(html) + "#png=" + figure + "&w=" + std::to_string(o.width) +
            "&h=" + std::to_string(o.height)};
    j.pid = StartProcess(args, j.profile->path() / "chromium.log");
    j.deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(o.timeout_s));
    running.push_back(std::move(j));
  };
  auto finish = [&](Job& j, int status) {
    if (status != 0 || !fs::exists(j.tmp) || fs::file_size(j.tmp, ec) == 0) {
      fs::remove(j.tmp, ec);
      std::string printed = ReadText(j.profile->path() / "chromium.log");
      if (printed.size() > 2000) printed = "…" + printed.substr(printed.size() - 2000);
      throw std::runtime_error("Chromium (" + o.chromium.string() +
                               ") wrote no image for figure '" + j.figure + "' (exit status " +
                               std::to_string(status) + "); it printed:\n" + printed);
    }
    ReplaceFile(j.tmp, j.out, ec);
    if (ec) throw std::runtime_error("cannot rename " + j.tmp.string() + ": " + ec.message());
  };

  try {
    std::size_t next = 0;
    while (next < figures.size() || !running.empty()) {
      while (next < figures.size() && running.size() < parallel) start(figures[next++]);
      for (std::size_t i = 0; i < running.size();) {
        int status = 0;
        const pid_t r = waitpid(running[i].pid, &status, WNOHANG);
        if (r == running[i].pid) {
          Job done = std::move(running[i]);
          running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
          finish(done, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
          continue;
        }
        if (r < 0) throw std::runtime_error("lost the Chromium process");
        if (std::chrono::steady_clock::now() > running[i].deadline) {
          throw std::runtime_error("Chromium did not finish figure '" + running[i].figure +
                                   "' within " + std::to_string(static_cast<int>(o.timeout_s)) +
                                   " s");
        }
        ++i;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (...) {
    kill_all();
    throw;
  }
  // in the order asked for
  std::vector<fs::path> ordered;
  for (const std::string& f : figures) ordered.push_back(fs::absolute(out_dir / (f + ".png")));
  return ordered;
}

}  // namespace omnisteer::report
