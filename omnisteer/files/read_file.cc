#include "omnisteer/files/read_file.h"

#include <cstdio>
#include <memory>
#include <system_error>

namespace omnisteer {

namespace fs = std::filesystem;

FileContents ReadWholeFile(const fs::path& path) {
  FileContents out;
  const auto fail = [&out](ReadFailure failure, std::string reason) {
    out.text.clear();
    out.failure = failure;
    out.reason = std::move(reason);
    return out;
  };
  std::error_code ec;
  if (!fs::exists(path, ec)) return fail(ReadFailure::kMissing, "missing");
  if (fs::is_directory(path, ec)) {
    return fail(ReadFailure::kDirectory, "is a directory, expected a file");
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(
      std::fopen(path.string().c_str(), "rb"), &std::fclose);
  if (!file) return fail(ReadFailure::kCannotOpen, "cannot be opened for reading");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return fail(ReadFailure::kCannotRead, "cannot be read: " + ec.message());
  out.text.resize(static_cast<std::size_t>(size));
  const std::size_t got = std::fread(out.text.data(), 1, out.text.size(), file.get());
  if (got != out.text.size()) return fail(ReadFailure::kCannotRead, "cannot be read (short read)");
  return out;
}

}  // namespace omnisteer
