#pragma once
/// @file
/// Always-on internal invariant checks (docs/conventions.md, "Errors and exit codes": the
/// internal invariants).
///
/// `OMNISTEER_CHECK(cond)` aborts with the condition text, file and line when an
/// internal invariant is broken. It is never used on user input: user input is
/// checked by `Validate` functions that collect `Problem`s (see diagnostics.h).

#include <cstdio>
#include <cstdlib>

namespace omnisteer::internal {
[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line) noexcept {
  std::fprintf(stderr, "omnisteer: internal check failed: %s at %s:%d\n", condition, file, line);
  std::abort();
}
}  // namespace omnisteer::internal

#define OMNISTEER_CHECK(condition)                                                  \
  do {                                                                              \
    if (!(condition)) ::omnisteer::internal::CheckFailed(#condition, __FILE__, __LINE__); \
  } while (false)
