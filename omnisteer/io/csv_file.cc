#include "omnisteer/io/csv_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/atomic_file.h"
#include "omnisteer/io/number_text.h"

namespace omnisteer::io {

namespace {

// a block of rows goes to the text once it holds this many cells (32 KiB of numbers; about
// 55 rows of the closed loop's 74 channels)
constexpr std::size_t kBlockCells = 4096;
// blocks waiting for the background thread before the caller waits for it
constexpr std::size_t kMaxQueuedBlocks = 4;
// the text is written out whenever it passes this many bytes: few writes, and few pages
// touched (each a page fault in a fresh process)
constexpr std::size_t kFlushBytes = 32 * 1024;
// text of one cell at most: FormatGeneral9's ≤ 16 characters or "-inf", and the separator
constexpr std::size_t kMaxCellChars = 17;

}  // namespace

/// The text of the blocks and the file, on the caller's thread or on a thread of its own.
class CsvFile::Writer {
 public:
  Writer(const std::filesystem::path& tmp_path, const std::string& header, bool background)
      : tmp_path_(tmp_path) {
    file_ = std::fopen(tmp_path_.string().c_str(), "wb");
    if (file_ == nullptr) {
      throw OutputError(tmp_path_.string(),
                        "cannot create " + tmp_path_.string() + ": " +
                            std::error_code(errno, std::generic_category()).message());
    }
    // the text is written in large pieces of its own: no second buffer
    std::setvbuf(file_, nullptr, _IONBF, 0);
    Write(header.data(), header.size());
    if (background) thread_ = std::thread([this] { Run(); });
  }

  ~Writer() {
    if (thread_.joinable()) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
      }
      work_.notify_one();
      thread_.join();
    }
    if (file_ != nullptr) std::fclose(file_);
  }

  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  [[nodiscard]] bool background() const { return thread_.joinable(); }

  /// Takes the rows of `block` (to be written in order) and leaves it empty.
  void Submit(Block* block) {
    if (!background()) {
      Format(*block);
      block->size = 0;
      block->row_sizes.clear();
      return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    room_.wait(lock, [this] { return queue_.size() < kMaxQueuedBlocks || !error_.empty(); });
    if (!error_.empty()) throw OutputError(tmp_path_.string(), error_);
    queue_.push_back(std::move(*block));
    if (spare_.empty()) {
      *block = Block{};
    } else {
      *block = std::move(spare_.back());
      spare_.pop_back();
    }
    lock.unlock();
    work_.notify_one();
  }

  /// Writes everything submitted and closes the file; throws the first failure.
  void Finish() {
    if (background()) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
      }
      work_.notify_one();
      thread_.join();
    } else {
      Flush();
    }
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!error_.empty()) throw OutputError(tmp_path_.string(), error_);
    if (!closed) {
      throw OutputError(tmp_path_.string(),
                        "cannot write " + tmp_path_.string() + ": " +
                            std::error_code(errno, std::generic_category()).message());
    }
  }

 private:
  void Write(const char* data, std::size_t size) {
    if (size > 0 && std::fwrite(data, 1, size, file_) != size) {
      throw OutputError(tmp_path_.string(),
                        "cannot write " + tmp_path_.string() + ": " +
                            std::error_code(errno, std::generic_category()).message());
    }
  }

  void Flush() {
    Write(text_.get(), used_);
    used_ = 0;
  }

  /// Room for `size` more characters (and FormatGeneral9's scratch) after the text.
  void Reserve(std::size_t size) {
    const std::size_t needed = size + kGeneral9MaxChars;
    if (used_ + needed <= capacity_) return;
    if (used_ > 0) Flush();
    if (needed <= capacity_) return;
    // a first block, or a row longer than all before: no copy (the text is empty)
    capacity_ = std::max(needed, kFlushBytes + kFlushBytes / 2);
    text_.reset(new char[capacity_]);  // not value-initialised: pages are touched as written
  }

  void Format(const Block& block) {
    const double* cell = block.cells.get();
    for (const std::uint32_t size : block.row_sizes) {
      Reserve(static_cast<std::size_t>(size) * kMaxCellChars + 1);
      char* p = text_.get() + used_;
      char* const row_start = p;
      for (std::uint32_t i = 0; i < size; ++i, ++cell) {
        const double value = *cell;
        if (std::isfinite(value)) {
          p = FormatGeneral9(p, value);
        } else {
          const char* text = std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
          const std::size_t length = std::strlen(text);
          std::memcpy(p, text, length);
          p += length;
        }
        *p++ = ',';
      }
      if (p > row_start) --p;  // the last separator becomes the end of the line
      *p++ = '\n';
      used_ = static_cast<std::size_t>(p - text_.get());
      if (used_ >= kFlushBytes) Flush();
    }
  }

  void Run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      work_.wait(lock, [this] { return !queue_.empty() || done_; });
      if (queue_.empty()) break;
      Block block = std::move(queue_.front());
      queue_.pop_front();
      const bool failed = !error_.empty();
      lock.unlock();
      std::string error;
      if (!failed) {
        try {
          Format(block);
        } catch (const std::exception& e) {
          error = e.what();
        }
      }
      block.size = 0;
      block.row_sizes.clear();
      lock.lock();
      if (!error.empty() && error_.empty()) error_ = error;
      spare_.push_back(std::move(block));
      room_.notify_one();
    }
    lock.unlock();
    std::string error;
    try {
      if (error_.empty()) Flush();
    } catch (const std::exception& e) {
      error = e.what();
    }
    lock.lock();
    if (!error.empty() && error_.empty()) error_ = error;
  }

  std::filesystem::path tmp_path_;
  std::FILE* file_ = nullptr;
  std::unique_ptr<char[]> text_;
  std::size_t capacity_ = 0;
  std::size_t used_ = 0;

  std::mutex mutex_;
  std::condition_variable work_;  // a block is queued, or the file is finished
  std::condition_variable room_;  // a queued block is written
  std::deque<Block> queue_;
  std::vector<Block> spare_;  // written blocks, their memory kept
  bool done_ = false;
  std::string error_;  // the first failure
  std::thread thread_;
};

CsvFile::CsvFile(std::filesystem::path path, Formatting formatting)
    : path_(std::move(path)), tmp_path_(path_.string() + ".tmp"), formatting_(formatting) {}

CsvFile::~CsvFile() {
  try {
    Close();
  } catch (...) {
    // a destructor must not throw; the temporary file stays behind
  }
}

bool CsvFile::background() const { return writer_ != nullptr && writer_->background(); }

void CsvFile::Open(const std::vector<std::string>& columns) {
  std::string header;
  for (const std::string& c : columns) {
    header += header.empty() ? "" : ",";
    header += c;
  }
  header += '\n';
  const bool background =
      formatting_ == Formatting::kBackground ||
      (formatting_ == Formatting::kAuto && std::thread::hardware_concurrency() > 1);
  writer_ = std::make_unique<Writer>(tmp_path_, header, background);
  block_cells_ = std::max(kBlockCells, columns.size());
  room_ = block_cells_ + columns.size();
  block_ = Block{};
  Submit();  // binds an empty block of room_ cells
  rows_ = 0;
}

void CsvFile::Grow() {
  // a row longer than the header: twice the room, the cells so far kept
  const std::size_t size = static_cast<std::size_t>(next_ - block_.cells.get());
  const std::size_t row = static_cast<std::size_t>(row_start_ - block_.cells.get());
  const std::size_t capacity = std::max<std::size_t>(2 * block_.capacity, 64);
  std::unique_ptr<double[]> cells(new double[capacity]);
  if (size > 0) std::memcpy(cells.get(), block_.cells.get(), size * sizeof(double));
  block_.cells = std::move(cells);
  block_.capacity = capacity;
  row_start_ = block_.cells.get() + row;
  next_ = block_.cells.get() + size;
  end_ = block_.cells.get() + capacity;
}

void CsvFile::EndRow() {
  block_.row_sizes.push_back(static_cast<std::uint32_t>(next_ - row_start_));
  row_start_ = next_;
  ++rows_;
  if (static_cast<std::size_t>(next_ - block_.cells.get()) >= block_cells_ && writer_ != nullptr) {
    Submit();
  }
}

void CsvFile::Submit() {
  // the rows ended so far (cells of a row not ended are dropped)
  block_.size = static_cast<std::size_t>(row_start_ - block_.cells.get());
  if (!block_.row_sizes.empty()) writer_->Submit(&block_);
  if (block_.capacity < room_) {            // a new block (not the memory of one written before)
    block_.cells.reset(new double[room_]);  // not value-initialised: touched as filled
    block_.capacity = room_;
  }
  block_.size = 0;
  block_.row_sizes.clear();
  row_start_ = next_ = block_.cells.get();
  end_ = block_.cells.get() + block_.capacity;
}

void CsvFile::Close() {
  if (writer_ == nullptr) return;
  block_.size = static_cast<std::size_t>(row_start_ - block_.cells.get());
  const std::unique_ptr<Writer> writer = std::move(writer_);
  if (!block_.row_sizes.empty()) writer->Submit(&block_);
  block_ = Block{};
  row_start_ = next_ = end_ = nullptr;
  writer->Finish();
  std::error_code ec;
  ReplaceFile(tmp_path_, path_, ec);
  if (ec) {
    throw OutputError(path_.string(), "cannot rename " + tmp_path_.string() + " to " +
                                          path_.string() + ": " + ec.message());
  }
}

}  // namespace omnisteer::io
