#include "omnisteer/io/output_folder.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "omnisteer/files/atomic_file.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"

namespace omnisteer::io {

namespace {

namespace fs = std::filesystem;

bool IsRunFile(const std::string& name) {
  for (const std::string_view f : kRunFolderFiles) {
    if (name == f) return true;
    if (name.size() == f.size() + 4 && name.compare(0, f.size(), f) == 0 &&
        name.compare(f.size(), 4, ".tmp") == 0) {
      return true;  // a temporary an older version left behind
    }
  }
  return false;
}

// the JSON object of `path`, or null when it is missing or not JSON
nlohmann::json ReadJson(const fs::path& path) {
  const FileContents file = ReadWholeFile(path);
  if (file.failure != ReadFailure::kNone) return nullptr;
  nlohmann::json j = nlohmann::json::parse(file.text, nullptr, false);
  return j.is_object() ? j : nlohmann::json();
}

// whether `dir` (holding only run files) was written by omnisteer run
bool MarkedAsRunFolder(const fs::path& dir) {
  const nlohmann::json description = ReadJson(dir / "run.json");
  if (!description.is_null()) return description.value("format", std::string()) == "omnisteer-run";
  const nlohmann::json summary = ReadJson(dir / "summary.json");
  return !summary.is_null() && summary.contains("omnisteer") && summary["omnisteer"].is_string() &&
         summary.contains("termination") && summary["termination"].is_string();
}

// this host's name as it can stand in a file name
std::string HostTag() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "host";
  std::string tag;
  for (const char* c = name; *c != '\0'; ++c) {
    const bool plain = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
                       (*c >= '0' && *c <= '9') || *c == '-';
    tag += plain ? *c : '_';
  }
  return tag.empty() ? "host" : tag;
}

// `<prefix><pid>-<n>[.old]` of a process of this host that is gone: its partial folder is debris
bool LeftByAGoneProcess(const std::string& name, const std::string& prefix) {
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  long long pid = 0;
  const char* first = name.data() + prefix.size();
  const auto r = std::from_chars(first, name.data() + name.size(), pid);
  if (r.ec != std::errc() || r.ptr == first || *r.ptr != '-' || pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::string WhyNotARunFolder(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (status.type() == fs::file_type::not_found) return {};
  if (ec) return dir.string() + " cannot be examined: " + ec.message();
  if (status.type() != fs::file_type::directory) {
    return dir.string() + " exists and is not a folder, expected a folder for the run's files";
  }
  std::vector<std::string> names;
  std::string foreign;  // the first entry (by name) a run does not write
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code type_ec;
    const bool file = it->symlink_status(type_ec).type() == fs::file_type::regular;
    if (!file || !IsRunFile(name)) {
      if (foreign.empty() || name < foreign) foreign = name;
    }
    names.push_back(name);
  }
  if (ec) return dir.string() + " cannot be read: " + ec.message();
  if (names.empty()) return {};
  const std::string expected =
      "; nothing was changed (expected a new or empty folder, or the folder of an earlier run)";
  if (!foreign.empty()) {
    return dir.string() + " is not empty and not a run folder: it holds '" + foreign +
           "', which omnisteer run does not write" + expected;
  }
  if (!MarkedAsRunFolder(dir)) {
    return dir.string() +
           " is not a run folder: neither its run.json nor its summary.json was written by "
           "omnisteer run" +
           expected;
  }
  return {};
}

RunOutputFolder::RunOutputFolder(fs::path target, std::string option)
    : target_(std::move(target)), option_(std::move(option)) {
  std::error_code ec;
  fs::path absolute = fs::absolute(target_, ec).lexically_normal();
  if (!absolute.empty() && absolute.filename().empty()) absolute = absolute.parent_path();
  resolved_ = fs::weakly_canonical(absolute, ec);
  if (ec) resolved_ = absolute;
  if (resolved_.filename().empty() || resolved_ == resolved_.root_path()) {
    throw InputError(option_,
                     target_.string() + " is the root folder, expected a folder of the run's own");
  }
  if (const std::string why = WhyNotARunFolder(resolved_); !why.empty()) {
    throw InputError(option_, why);
  }
  const fs::path parent = resolved_.parent_path();
  try {
    CreateOutputFolder(parent, option_);
  } catch (const InputError&) {
    throw InputError(option_, "cannot create the output directory " + target_.string() + ": " +
                                  parent.string() + " is not a folder");
  }
  // debris of runs into the same folder that were killed before they could clean up
  const std::string prefix = "." + resolved_.filename().string() + ".partial-" + HostTag() + "-";
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    if (LeftByAGoneProcess(it->path().filename().string(), prefix)) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
  const std::string own = prefix + std::to_string(::getpid()) + "-";
  for (int n = 0;; ++n) {
    partial_ = parent / (own + std::to_string(n));
    if (fs::create_directory(partial_, ec)) break;
    if (ec || n >= 1000) {
      throw OutputError(partial_.string(), "cannot create a folder for the run's files next to " +
                                               target_.string() + " (" + partial_.string() + ")" +
                                               (ec ? ": " + ec.message() : std::string()));
    }
  }
}

RunOutputFolder::~RunOutputFolder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(partial_, ignored);
}

void RunOutputFolder::Commit() {
  if (committed_) return;
  if (const std::string why = WhyNotARunFolder(resolved_); !why.empty()) {
    throw InputError(option_, why);
  }
  std::error_code ec;
  ReplaceFolder(partial_, resolved_, ec);
  if (ec) {
    throw OutputError(target_.string(), "cannot move the run's files from " + partial_.string() +
                                            " to " + target_.string() + ": " + ec.message());
  }
  committed_ = true;
}

}  // namespace omnisteer::io
