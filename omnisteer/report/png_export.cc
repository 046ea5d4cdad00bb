#include "omnisteer/report/png_export.h"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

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

// runs `args` (no shell) with stdout and stderr into `log`; returns the exit status, or throws
// after killing it when it runs longer than `timeout_s`
int RunProcess(const std::vector<std::string>& args, const fs::path& log, double timeout_s) {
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
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (r < 0) throw std::runtime_error("lost the Chromium process");
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      throw std::runtime_error("Chromium did not finish within " +
                               std::to_string(static_cast<int>(timeout_s)) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool IsExecutable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0;
}

std::string FileUrl(const fs::path& p) {
  std::string out = "file://";
  for (unsigned char c : fs::absolute(p).lexically_normal().string()) {
    const bool plain = std::isalnum(c) != 0 || c == '/' || c == '-' || c == '_' || c == '.' ||
                       c == '~';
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

std::vector<std::string> MainFigures(const std::string& kind) {
  if (kind == "closed_loop") {
    return {"path",   "deviation", "speed",       "body_angle", "steering",
            "wheel_speed", "torques", "wheel_loads", "slip",       "accelerations"};
  }
  return {"path", "speed", "wheel_loads", "slip", "accelerations", "steering_torque",
          "drive_torque"};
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
  std::vector<fs::path> written;
  for (const std::string& figure : figures) {
    TempFolder profile("omnisteer_chromium_");
    const fs::path out = fs::absolute(out_dir / (figure + ".png"));
    const fs::path tmp = fs::absolute(out_dir / (figure + ".png.tmp.png"));
    fs::remove(tmp, ec);
    const fs::path log = profile.path() / "chromium.log";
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
        "--user-data-dir=" + (profile.path() / "profile").string(),
        "--window-size=" + std::to_string(o.width) + "," + std::to_string(o.height),
        "--virtual-time-budget=15000",
        "--screenshot=" + tmp.string(),
        FileUrl(html) + "#png=" + figure};
    const int status = RunProcess(args, log, o.timeout_s);
    if (status != 0 || !fs::exists(tmp) || fs::file_size(tmp, ec) == 0) {
      fs::remove(tmp, ec);
      std::string printed = ReadText(log);
      if (printed.size() > 2000) printed = "…" + printed.substr(printed.size() - 2000);
      throw std::runtime_error("Chromium (" + o.chromium.string() + ") wrote no image for figure '" +
                               figure + "' (exit status " + std::to_string(status) +
                               "); it printed:\n" + printed);
    }
    fs::rename(tmp, out, ec);
    if (ec) throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
    written.push_back(out);
  }
  return written;
}

}  // namespace omnisteer::report
