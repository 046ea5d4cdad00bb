#include "omnisteer/report/png_export.h"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>

#include "omnisteer/files/atomic_file.h"
#include "omnisteer/files/read_file.h"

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

// starts `args` (no shell) with stdout into `out` and stderr into `log`, in its own process
// group
pid_t StartProcess(const std::vector<std::string>& args, const fs::path& out, const fs::path& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + args.front() + " (fork failed)");
  if (pid == 0) {
    const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out_fd >= 0) {
      dup2(out_fd, 1);
      close(out_fd);
    }
    const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log_fd >= 0) {
      dup2(log_fd, 2);
      close(log_fd);
    }
    const int null_in = open("/dev/null", O_RDONLY);
    if (null_in >= 0) dup2(null_in, 0);
    setpgid(0, 0);  // its own process group, so a timeout ends its helpers too
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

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

// the bytes of standard base64 `text` (RFC 4648, with or without padding); nullopt when it
// holds another character
std::optional<std::string> DecodeBase64(std::string_view text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  while (!text.empty() && text.back() == '=') text.remove_suffix(1);
  std::string out;
  out.reserve(text.size() * 3 / 4);
  unsigned bits = 0;
  int count = 0;
  for (const char c : text) {
    const int v = value(c);
    if (v < 0) return std::nullopt;
    bits = (bits << 6) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xFFu);
    }
  }
  return out;
}

// the text of the first <pre class="CLASS" data-figure="FIGURE"> in `dom` (Chromium's
// --dump-dom), or nullopt
std::optional<std::string_view> PreText(std::string_view dom, std::string_view css_class,
                                        std::string_view figure) {
  const std::string open =
      "<pre class=\"" + std::string(css_class) + "\" data-figure=\"" + std::string(figure) + "\">";
  const std::size_t start = dom.find(open);
  if (start == std::string_view::npos) return std::nullopt;
  const std::size_t begin = start + open.size();
  const std::size_t end = dom.find("</pre>", begin);
  if (end == std::string_view::npos) return std::nullopt;
  return dom.substr(begin, end - begin);
}

// the PNG of `figure` that the page put into the dump, or an exception with what went wrong
std::string FigurePng(std::string_view dom, const std::string& figure,
                      const std::string& chromium_said) {
  if (const auto error = PreText(dom, "png-error", figure)) {
    throw std::runtime_error("the report cannot render figure '" + figure +
                             "': " + std::string(*error));
  }
  const auto url = PreText(dom, "png-out", figure);
  constexpr std::string_view kPrefix = "data:image/png;base64,";
  if (!url || url->substr(0, kPrefix.size()) != kPrefix) {
    throw std::runtime_error("Chromium gave no image for figure '" + figure + "'; it printed:\n" +
                             chromium_said);
  }
  const std::optional<std::string> png = DecodeBase64(url->substr(kPrefix.size()));
  constexpr std::string_view kSignature = "\x89PNG\r\n\x1a\n";
  if (!png || png->substr(0, kSignature.size()) != kSignature) {
    throw std::runtime_error("the image Chromium gave for figure '" + figure +
                             "' is not a PNG file");
  }
  return *png;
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
  CreateOutputFolder(out_dir, "--png");
  std::vector<fs::path> written;
  if (figures.empty()) return written;
  // one Chromium for every figure: the page draws them one after the other and puts each as a
  // PNG data URL into the document, which --dump-dom prints once the page is idle
  const TempFolder profile("omnisteer_chromium_");
  const fs::path dom_file = profile.path() / "dom.html";
  const fs::path log_file = profile.path() / "chromium.log";
  std::string list;
  for (const std::string& f : figures) list += (list.empty() ? "" : ",") + f;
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
      "--virtual-time-budget=" + std::to_string(15000 * figures.size()),
      "--dump-dom",
      FileUrl(html) + "#pngs=" + list + "&w=" + std::to_string(o.width) +
          "&h=" + std::to_string(o.height)};
  const pid_t pid = StartProcess(args, dom_file, log_file);
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(o.timeout_s * static_cast<double>(figures.size())));
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0) throw std::runtime_error("lost the Chromium process");
    if (std::chrono::steady_clock::now() > deadline) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      throw std::runtime_error("Chromium did not render the " + std::to_string(figures.size()) +
                               " figures within " + std::to_string(static_cast<int>(o.timeout_s)) +
                               " s each");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // what Chromium said, for the message of a figure it gave no image for
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::string printed = ReadWholeFile(log_file).text;  // "": it wrote nothing
  if (printed.size() > 2000) printed = "…" + printed.substr(printed.size() - 2000);
  const std::string chromium_said = "(exit status " + std::to_string(code) + ")\n" + printed;
  const std::string dom = ReadWholeFile(dom_file).text;
  // every image first, then the files: a figure that fails leaves every earlier file as it was
  std::vector<std::string> pngs;
  for (const std::string& f : figures) pngs.push_back(FigurePng(dom, f, chromium_said));
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const fs::path out = fs::absolute(out_dir / (figures[i] + ".png"));
    WriteTextAtomically(pngs[i], out);
    written.push_back(out);
  }
  return written;
}

}  // namespace omnisteer::report
