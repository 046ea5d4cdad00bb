#pragma once
/// @file
/// What the fuzz targets share: the input bytes as text, and the one place that decides what
/// counts as a finding. A reader answers bad input with `InputError` (core/diagnostics.h), as
/// the commands report it (exit 2); every other exception, a crash, a sanitizer report or a
/// hang is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "omnisteer/core/diagnostics.h"

namespace omnisteer::fuzz {

/// The input bytes as a string (any bytes: the readers check the encoding themselves).
[[nodiscard]] inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return size == 0 ? std::string() : std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `body`; an `InputError` is the reader's answer to bad input and is no finding.
template <typename Body>
void AcceptInputErrors(Body&& body) {
  try {
    body();
  } catch (const InputError&) {
  }
}

}  // namespace omnisteer::fuzz

/// The entry point of every target (libFuzzer's, and the regression replay's, replay_main.cc).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
