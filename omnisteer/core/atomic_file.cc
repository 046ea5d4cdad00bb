#include "omnisteer/core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace omnisteer {

void WriteTextAtomically(const std::string& text, const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::FILE* f = std::fopen(tmp.string().c_str(), "wb");
  if (f == nullptr) {
    throw std::runtime_error("cannot create " + tmp.string() + ": " +
                             std::error_code(errno, std::generic_category()).message());
  }
  const bool written =
      std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const bool closed = std::fclose(f) == 0;
  std::error_code ignored;
  if (!written || !closed) {
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
  }
}

}  // namespace omnisteer
