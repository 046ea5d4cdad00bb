#pragma once
/// @file
/// Where omnisteer finds the files it ships (the default tyre, the design-study scenarios).
///
/// `FindDataFile("tyres/robot_10in.tir")` returns the first existing file among, in this order:
///  1. `$OMNISTEER_DATA_DIR/<relative>` when the environment variable is set (a user override);
///  2. `<dir of the running executable>/../share/omnisteer/<relative>` (an installed tool: the
///     top-level CMakeLists.txt installs `data/` and `scenarios/` to
///     `${CMAKE_INSTALL_DATADIR}/omnisteer`);
///  3. `<install prefix>/share/omnisteer/<relative>` (the compile-time
///     `OMNISTEER_INSTALL_DATA_DIR`, for programs linked against an installed library);
///  4. the project's source tree (the compile-time `OMNISTEER_DATA_DIR` = `<source>/data`, and
///     its parent for `scenarios/…`), so that programs run from a build tree find the files.
/// The installed layout is `share/omnisteer/{tyres,scenarios}`; in the source tree the tyres
/// are under `data/` and the scenarios at the top, hence the two source candidates.

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace omnisteer {

/// The directories searched, in order (existing or not).
[[nodiscard]] std::vector<std::filesystem::path> DataSearchPaths();

/// The first existing `dir/relative` over `DataSearchPaths()`, or nullopt.
[[nodiscard]] std::optional<std::filesystem::path> FindDataFile(std::string_view relative);

}  // namespace omnisteer
