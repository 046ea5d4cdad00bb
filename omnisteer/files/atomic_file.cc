#include "omnisteer/files/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#if defined(__linux__)
#include <fcntl.h>  // AT_FDCWD
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc 2.28)
#endif

#include "omnisteer/core/diagnostics.h"

namespace omnisteer {

void ReplaceFile(const std::filesystem::path& from, const std::filesystem::path& to,
                 std::error_code& ec) noexcept {
  ec.clear();
#if defined(__linux__) && defined(RENAME_EXCHANGE)
  // `to` is a file: swap the two names atomically, then remove the old file (now under
  // `from`); no `to` yet, anything else there (a folder stays and the rename fails), or no
  // exchange on this file system: the plain rename below
  std::error_code status_ec;
  if (std::filesystem::symlink_status(to, status_ec).type() ==
          std::filesystem::file_type::regular &&
      ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) {
    std::error_code ignored;  // a left-over old file loses nothing
    std::filesystem::remove(from, ignored);
    return;
  }
#endif
  std::filesystem::rename(from, to, ec);
}

void ReplaceFolder(const std::filesystem::path& from, const std::filesystem::path& to,
                   std::error_code& ec) noexcept {
  namespace fs = std::filesystem;
  ec.clear();
  std::error_code status_ec;
  const fs::file_type existing = fs::symlink_status(to, status_ec).type();
  if (existing == fs::file_type::not_found) {
    fs::rename(from, to, ec);
    return;
  }
  if (existing != fs::file_type::directory) {
    ec = std::make_error_code(std::errc::not_a_directory);
    return;
  }
  std::error_code ignored;  // a left-over old folder loses nothing of the new one
#if defined(__linux__) && defined(RENAME_EXCHANGE)
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(from, ignored);
    return;
  }
#endif
  // no exchange: the old folder aside, the new one in, the old one removed (or back on failure)
  fs::path old = from;
  old += ".old";
  fs::rename(to, old, ec);
  if (ec) return;
  fs::rename(from, to, ec);
  if (ec) {
    fs::rename(old, to, ignored);
    return;
  }
  fs::remove_all(old, ignored);
}

void CreateOutputFolder(const std::filesystem::path& dir, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // the nearest part of the path that exists must be a folder
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    const fs::file_status status = fs::status(p, ec);
    if (fs::exists(status)) {
      if (!fs::is_directory(status)) {
        throw InputError(option, "cannot create the output directory " + dir.string() + ": " +
                                     (p == dir ? dir.string() + " exists and" : p.string()) +
                                     " is not a folder");
      }
      break;
    }
    if (p == p.root_path() || p.parent_path() == p) break;
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw OutputError(dir.string(), "cannot create the output directory " + dir.string() + ": " +
                                        (ec ? ec.message() : "it is not there after creating it"));
  }
}

void WriteTextAtomically(const std::string& text, const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::FILE* f = std::fopen(tmp.string().c_str(), "wb");
  if (f == nullptr) {
    throw OutputError(path.string(), "cannot create " + tmp.string() + ": " +
                                         std::error_code(errno, std::generic_category()).message());
  }
  const bool written =
      std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  const int error = written ? errno : write_errno;
  std::error_code ignored;
  if (!written || !closed) {
    std::filesystem::remove(tmp, ignored);
    throw OutputError(path.string(), "cannot write " + tmp.string() + ": " +
                                         std::error_code(error, std::generic_category()).message());
  }
  std::error_code ec;
  ReplaceFile(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ignored);
    throw OutputError(path.string(),
                      "cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

}  // namespace omnisteer
