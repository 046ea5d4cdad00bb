// The regression replay of a fuzz target without libFuzzer, built with the ordinary test build
// (GCC or Clang, with or without sanitizers): every file named on the command line, and every
// file of every directory named, through LLVMFuzzerTestOneInput once, in name order. A finding
// is an exception other than InputError (reported here with the file's name and exit 1), or
// whatever the build's sanitizers or a crash make of it.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz/fuzz_input.h"
#include "omnisteer/files/read_file.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path arg(argv[i]);
    if (fs::is_directory(arg)) {
      for (const fs::directory_entry& e : fs::directory_iterator(arg)) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
    } else if (fs::is_regular_file(arg)) {
      files.push_back(arg);
    } else {
      std::fprintf(stderr, "%s: not a file or a directory\n", argv[i]);
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    const omnisteer::FileContents input = omnisteer::ReadWholeFile(f);
    if (input.failure != omnisteer::ReadFailure::kNone) {
      std::fprintf(stderr, "%s: %s\n", f.c_str(), input.reason.c_str());
      return 2;
    }
    try {
      (void)LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.text.data()),
                                   input.text.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: finding: exception other than InputError: %s\n", f.c_str(),
                   e.what());
      return 1;
    } catch (...) {
      std::fprintf(stderr, "%s: finding: exception of an unknown type\n", f.c_str());
      return 1;
    }
  }
  std::printf("%zu inputs replayed without a finding\n", files.size());
  return 0;
}
