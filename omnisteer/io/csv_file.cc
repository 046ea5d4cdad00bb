#include "omnisteer/io/csv_file.h"

#include <cerrno>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "omnisteer/io/number_text.h"

namespace omnisteer::io {

namespace {

// written out whenever a row ends past 64 KiB: small enough that a fresh process touches few
// pages (each a page fault), large enough that the writes are few
constexpr std::size_t kBufferSize = 64 * 1024;
// room for one row: at most ~2600 channels of ≤ 25 characters
constexpr std::size_t kRowReserve = 64 * 1024;

}  // namespace

CsvFile::CsvFile(std::filesystem::path path)
    : path_(std::move(path)), tmp_path_(path_.string() + ".tmp") {}

CsvFile::~CsvFile() {
  try {
    Close();
  } catch (...) {
    // a destructor must not throw; the temporary file stays behind
  }
}

void CsvFile::Open(const std::vector<std::string>& columns) {
  file_ = std::fopen(tmp_path_.string().c_str(), "wb");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot create " + tmp_path_.string() + ": " +
                             std::error_code(errno, std::generic_category()).message());
  }
  buffer_.assign(kBufferSize + kRowReserve, '\0');
  used_ = 0;
  rows_ = 0;
  std::string header;
  for (const std::string& c : columns) {
    header += header.empty() ? "" : ",";
    header += c;
  }
  header += '\n';
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) {
    throw std::runtime_error("cannot write " + tmp_path_.string());
  }
}

void CsvFile::Put(double value) {
  if (std::isfinite(value)) {
    char* begin = buffer_.data() + used_;
    used_ = static_cast<std::size_t>(FormatGeneral9(begin, value) - buffer_.data());
  } else {
    const char* text = std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    for (const char* p = text; *p != '\0'; ++p) buffer_[used_++] = *p;
  }
  buffer_[used_++] = ',';
}

void CsvFile::EndRow() {
  if (used_ > 0) buffer_[used_ - 1] = '\n';
  ++rows_;
  if (used_ >= kBufferSize) Flush();
}

void CsvFile::Flush() {
  if (file_ == nullptr || used_ == 0) return;
  if (std::fwrite(buffer_.data(), 1, used_, file_) != used_) {
    throw std::runtime_error("cannot write " + tmp_path_.string());
  }
  used_ = 0;
}

void CsvFile::Close() {
  if (file_ == nullptr) return;
  Flush();
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error("cannot write " + tmp_path_.string());
  std::error_code ec;
  std::filesystem::rename(tmp_path_, path_, ec);
  if (ec) {
    throw std::runtime_error("cannot rename " + tmp_path_.string() + " to " + path_.string() +
                             ": " + ec.message());
  }
}

}  // namespace omnisteer::io
