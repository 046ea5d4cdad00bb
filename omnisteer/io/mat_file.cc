#include "omnisteer/io/mat_file.h"

#include <matio.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <system_error>
#include <vector>

#include "omnisteer/core/diagnostics.h"
#include "omnisteer/files/read_file.h"

namespace omnisteer::io {

namespace {

// a variable owned until it is written or handed to its parent
struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarDeleter>;

Var Doubles(const char* name, const std::vector<double>& values, bool column) {
  std::size_t dims[2] = {column ? values.size() : 1, column ? 1 : values.size()};
  // (matio copies the data)
  return Var(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                           const_cast<double*>(values.data()), 0));
}

Var Text(const char* name, const std::string& text) {
  std::size_t dims[2] = {1, text.size()};
  return Var(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims,
                           const_cast<char*>(text.data()), 0));
}

Var Logical(const char* name, bool value) {
  std::size_t dims[2] = {1, 1};
  unsigned char v = value ? 1 : 0;
  return Var(Mat_VarCreate(name, MAT_C_UINT8, MAT_T_UINT8, 2, dims, &v, MAT_F_LOGICAL));
}

// the fields' MATLAB names of an object, made unique by a suffix
std::vector<std::string> FieldNames(const nlohmann::json& object) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (auto it = object.begin(); it != object.end(); ++it) {
    std::string n = MatlabName(it.key());
    const std::string base = n;
    for (int k = 2; used.count(n) != 0; ++k) n = MatlabName(base + "_" + std::to_string(k));
    used.insert(n);
    names.push_back(n);
  }
  return names;
}

Var FromJson(const char* name, const nlohmann::json& j) {
  if (j.is_null()) return Doubles(name, {}, false);
  if (j.is_boolean()) return Logical(name, j.get<bool>());
  if (j.is_number()) return Doubles(name, {j.get<double>()}, false);
  if (j.is_string()) return Text(name, j.get<std::string>());
  if (j.is_object()) {
    const std::vector<std::string> names = FieldNames(j);
    std::vector<const char*> fields;
    for (const std::string& n : names) fields.push_back(n.c_str());
    fields.push_back(nullptr);
    const std::size_t dims[2] = {1, 1};
    Var s(Mat_VarCreateStruct2(name, 2, dims, fields.data()));
    std::size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      Var field = FromJson(names[i].c_str(), it.value());
      Mat_VarSetStructFieldByName(s.get(), names[i].c_str(), 0, field.release());
    }
    return s;
  }
  // an array: of numbers a row vector, else a cell row
  bool numbers = true;
  for (const nlohmann::json& e : j) numbers = numbers && e.is_number();
  if (numbers) {
    std::vector<double> v;
    for (const nlohmann::json& e : j) v.push_back(e.get<double>());
    return Doubles(name, v, false);
  }
  std::size_t dims[2] = {1, j.size()};
  Var cell(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  int index = 0;
  for (const nlohmann::json& e : j) Mat_VarSetCell(cell.get(), index++, FromJson(nullptr, e).release());
  return cell;
}

class MatFile {
 public:
  explicit MatFile(const std::filesystem::path& path) : path_(path) {
    mat_ = Mat_CreateVer(path.string().c_str(), nullptr, MAT_FT_MAT5);
    if (mat_ == nullptr) throw OutputError(path.string(), "cannot create " + path.string());
  }
  ~MatFile() {
    if (mat_ != nullptr) Mat_Close(mat_);
  }
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;
  void Write(Var v) {
    if (!v || Mat_VarWrite(mat_, v.get(), MAT_COMPRESSION_ZLIB) != 0) {
      throw OutputError(path_.string(), "cannot write a variable to " + path_.string());
    }
  }
  void Close() {
    const int status = Mat_Close(mat_);
    mat_ = nullptr;
    if (status != 0) throw OutputError(path_.string(), "cannot close " + path_.string());
  }

 private:
  std::filesystem::path path_;
  mat_t* mat_ = nullptr;
};

// `path` written by `fill` into `path`.tmp, closed and renamed into place; on any failure the
// temporary is removed and `path` left as it was
template <typename Fill>
void WriteAtomically(const std::filesystem::path& path, Fill&& fill) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  try {
    MatFile mat(tmp);
    fill(mat);
    mat.Close();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw OutputError(path.string(), "cannot rename " + tmp.string() + " to " + path.string());
  }
}

}  // namespace

std::string MatlabName(const std::string& name) {
  std::string out;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    out += (std::isalnum(u) != 0 && u < 128) || c == '_' ? c : '_';
  }
  if (out.empty() || std::isalpha(static_cast<unsigned char>(out.front())) == 0) out = "x" + out;
  if (out.size() > 63) out.resize(63);
  return out;
}

namespace {

// the unique MATLAB names of `names`; throws InputError naming the file on a clash or a name the
// file's own variables take
std::vector<std::string> VariableNames(const std::vector<std::string>& columns,
                                       const std::filesystem::path& path,
                                       std::initializer_list<const char*> reserved) {
  std::vector<std::string> names;
  std::set<std::string> used(reserved.begin(), reserved.end());
  for (const std::string& c : columns) {
    const std::string n = MatlabName(c);
    if (!used.insert(n).second) {
      throw InputError(path.string(), "column '" + c + "' is named '" + n +
                                          "' in MATLAB, as another column or a variable of the "
                                          "file; expected distinct names");
    }
    names.push_back(n);
  }
  return names;
}

// a finite number spelled as the whole cell
bool FiniteNumber(const std::string& cell, double* value) {
  const char* begin = cell.data();
  const char* end = begin + cell.size();
  const auto r = std::from_chars(begin, end, *value);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(*value);
}

}  // namespace

void WriteMatFile(const CsvTable& table, const nlohmann::json& summary,
                  const std::filesystem::path& path) {
  std::vector<std::string> columns;
  for (const CsvChannel& c : table.channels) columns.push_back(c.name);
  const std::vector<std::string> names = VariableNames(columns, path, {"units", "summary"});
  WriteAtomically(path, [&](MatFile& mat) {
    for (std::size_t i = 0; i < table.channels.size(); ++i) {
      mat.Write(Doubles(names[i].c_str(), table.channels[i].values, true));
    }
    nlohmann::json units = nlohmann::json::object();
    for (std::size_t i = 0; i < table.channels.size(); ++i) units[names[i]] = table.channels[i].unit;
    mat.Write(FromJson("units", units));
    if (!summary.is_null()) mat.Write(FromJson("summary", summary));
  });
}

void WriteMatTable(const std::vector<std::string>& columns,
                   const std::vector<std::vector<std::string>>& rows,
                   const std::filesystem::path& path) {
  const std::vector<std::string> names = VariableNames(columns, path, {});
  WriteAtomically(path, [&](MatFile& mat) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::vector<double> numbers;
      bool numeric = true;
      for (const std::vector<std::string>& row : rows) {
        const std::string& cell = c < row.size() ? row[c] : std::string();
        double v = std::numeric_limits<double>::quiet_NaN();
        if (!cell.empty() && !FiniteNumber(cell, &v)) numeric = false;
        numbers.push_back(v);
      }
      if (numeric) {
        mat.Write(Doubles(names[c].c_str(), numbers, true));
        continue;
      }
      std::size_t dims[2] = {rows.size(), 1};
      Var cell(Mat_VarCreate(names[c].c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
      for (std::size_t r = 0; r < rows.size(); ++r) {
        Mat_VarSetCell(cell.get(), static_cast<int>(r),
                       Text(nullptr, c < rows[r].size() ? rows[r][c] : std::string()).release());
      }
      mat.Write(std::move(cell));
    }
  });
}

void WriteTimeSeriesMat(const std::filesystem::path& csv, const nlohmann::json& summary,
                        const std::filesystem::path& mat) {
  const FileContents file = ReadWholeFile(csv);
  if (file.failure != ReadFailure::kNone) {
    throw OutputError(csv.string(), "cannot read back " + csv.string() + ": " + file.reason);
  }
  WriteMatFile(ParseCsvTable(file.text, csv.string(), {.time_first = true}), summary, mat);
}

}  // namespace omnisteer::io
