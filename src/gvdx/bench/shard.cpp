#include "gvdx/bench/shard.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "gvdx/bench/run_record.h"
#include "gvdx/common/error.h"
#include "gvdx/io/text_file.h"

namespace gvdx {
namespace {

// PREFIX K-of-N.json, K and N decimal digits (std::regex is not used: GCC 12 warns inside
// libstdc++'s regex under the sanitizer build).
bool isShardRecordName(const std::string& name, const std::string& prefix) {
  const std::string suffix = ".json";
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  const std::string middle =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  const std::size_t of = middle.find("-of-");
  auto digits = [](const std::string& t) {
    return !t.empty() &&
           std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  return of != std::string::npos && digits(middle.substr(0, of)) && digits(middle.substr(of + 4));
}

}  // namespace

std::string Shard::text() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

std::string Shard::fileStem() const {
  return "shard-" + std::to_string(index) + "-of-" + std::to_string(count);
}

namespace {

// A decimal number of at most 9 digits (no sign, no spaces): the parts of "K/N".
bool parseCount(const std::string& text, int& out) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = std::stoi(text);
  return true;
}

}  // namespace

Shard parseShard(const std::string& text) {
  const std::string usage = "--shard " + text +
                            ": want K/N, 0 <= K < N <= " + std::to_string(kMaxShards) +
                            " (K counts from 0)";
  const std::size_t slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parseCount(text.substr(0, slash), s.index) ||
      !parseCount(text.substr(slash + 1), s.count))
    throw InputError(usage);
  if (s.count < 1 || s.count > kMaxShards || s.index >= s.count) throw InputError(usage);
  return s;
}

std::vector<std::filesystem::path> shardRecordFiles(const std::string& dir,
                                                    const std::string& prefix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": no such folder");
  std::vector<fs::path> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (isShardRecordName(it->path().filename().string(), prefix)) files.push_back(it->path());
  if (ec) throw InputError(dir + ": cannot read the folder: " + ec.message());
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw InputError(dir + ": no shard record (" + prefix + "K-of-N.json) in the folder");
  return files;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  writeTextFile(tmp, text);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot write the file: " + ec.message());
}

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

}  // namespace gvdx
