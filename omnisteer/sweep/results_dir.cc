#include "omnisteer/sweep/results_dir.h"

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "omnisteer/files/atomic_file.h"
#include "omnisteer/core/diagnostics.h"
#include "omnisteer/sweep/variant_run.h"

namespace omnisteer::sweep {

namespace fs = std::filesystem;

fs::path RunRecordPath(const fs::path& dir, long long run_id) {
  char shard[32];
  char name[48];
  std::snprintf(shard, sizeof shard, "%04lld", run_id / 1000);
  std::snprintf(name, sizeof name, "%06lld.json", run_id);
  return dir / "runs" / shard / name;
}

void OpenResultsDir(const fs::path& dir, const std::string& fingerprint, long long run_count,
                    const std::vector<std::string>& header, const std::string& option,
                    const std::string& name, const std::string& sweep_file) {
  CreateOutputFolder(dir / "runs", option);
  // the manifest or the table of a sweep killed while writing them
  for (const char* debris : {"sweep.json.tmp", "results.csv.tmp"}) {
    std::error_code ignored;
    fs::remove(dir / debris, ignored);
  }
  const fs::path manifest = dir / "sweep.json";
  if (fs::exists(manifest)) {
    nlohmann::json m;
    try {
      std::ifstream in(manifest);
      m = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw InputError(option, manifest.string() + " is not a sweep manifest (" + e.what() +
                                   "); use another directory or remove it");
    }
    const std::string found = m.value("fingerprint", std::string());
    if (found != fingerprint || m.value("run_count", -1LL) != run_count ||
        m.value("header", nlohmann::json()) != nlohmann::json(header)) {
      throw InputError(option, dir.string() + " holds the results of another sweep (fingerprint " +
                                   found + ", this sweep " + fingerprint +
                                   "): resuming needs the same sweep and base scenario; use "
                                   "another directory or remove it");
    }
    return;
  }
  nlohmann::json m;
  m["omnisteer"] = "0.1.0";
  m["fingerprint"] = fingerprint;
  m["run_count"] = run_count;
  m["header"] = header;
  if (!name.empty()) m["name"] = name;
  if (!sweep_file.empty()) m["sweep_file"] = sweep_file;
  WriteTextAtomically(m.dump(2) + "\n", manifest);
}

void WriteRunRecord(const fs::path& dir, const nlohmann::json& record) {
  const fs::path path = RunRecordPath(dir, record.at("run_id").get<long long>());
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  WriteTextAtomically(record.dump(1) + "\n", path);
}

std::map<long long, nlohmann::json> LoadRunRecords(const fs::path& dir, long long run_count,
                                                   bool remove_partial) {
  std::map<long long, nlohmann::json> records;
  const fs::path runs = dir / "runs";
  std::error_code ec;
  if (!fs::is_directory(runs, ec)) return records;
  for (const fs::directory_entry& shard : fs::directory_iterator(runs, ec)) {
    if (!shard.is_directory()) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(shard.path(), ec)) {
      const fs::path p = e.path();
      if (p.extension() == ".tmp") {
        if (remove_partial) fs::remove(p, ec);  // a run killed while being written: redone
        continue;
      }
      if (p.extension() != ".json") continue;
      try {
        std::ifstream in(p);
        nlohmann::json r = nlohmann::json::parse(in);
        const long long id = r.at("run_id").get<long long>();
        if (id < 0 || id >= run_count || RunRecordPath(dir, id) != p) continue;
        records.emplace(id, std::move(r));
      } catch (const std::exception&) {
        continue;
      }
    }
  }
  return records;
}

void WriteResultsTable(const fs::path& dir, const std::vector<std::string>& header,
                       const std::map<long long, std::string>& rows) {
  std::string text = CsvLine(header) + "\n";
  std::size_t size = text.size();
  for (const auto& [id, line] : rows) size += line.size() + 1;
  text.reserve(size);
  for (const auto& [id, line] : rows) {
    text += line;
    text += '\n';
  }
  WriteTextAtomically(text, dir / "results.csv");
}

}  // namespace omnisteer::sweep
