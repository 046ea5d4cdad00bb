#pragma once
/// @file
/// Test support: the Project Chrono PAC2002 property file (`tests/data/tir/mf_185_80R14.tir`, read
/// from the project root) turned into an MF 6.1 file — FITTYP 61, an
/// `[OPERATING_CONDITIONS]` section with INFLPRES and NOMPRES, and further keys inserted after
/// their sections' headers — for tests of the MF 6.1 forms and of the pressure options.

#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

namespace omnisteer::test_support {

/// The text of the MF 6.1 file at `inflation_pressure` against `nominal_pressure` [Pa], with
/// `keys` ({section, "KEY = value\n…"}) added; keys the shared file has already must be
/// changed in the parameters instead (a `.tir` key may appear once). Empty when the shared file
/// or a section is not found.
inline std::string Mf61Text(double inflation_pressure, double nominal_pressure,
                            std::initializer_list<std::pair<std::string, std::string>> keys = {}) {
  std::ifstream in("tests/data/tir/mf_185_80R14.tir");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::string pac = "PROPERTY_FILE_FORMAT     ='PAC2002'";
  const std::size_t at = text.find(pac);
  if (at == std::string::npos) return "";
  text.replace(at, pac.size(), "PROPERTY_FILE_FORMAT     ='MF_61'\nFITTYP = 61");
  text += "[OPERATING_CONDITIONS]\nINFLPRES = " + std::to_string(inflation_pressure) +
          "\nNOMPRES = " + std::to_string(nominal_pressure) + "\n";
  for (const auto& [section, lines] : keys) {
    // after the header line (the shared file has CRLF line ends)
    const std::size_t header = text.find("[" + section + "]");
    if (header == std::string::npos) return "";
    text.insert(text.find('\n', header) + 1, lines);
  }
  return text;
}

}  // namespace omnisteer::test_support
