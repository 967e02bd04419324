#pragma once
// Shared by the libFuzzer targets (fuzz/README.md): a private scratch directory, input
// files written into it, and the two outcomes of a target. InputError (and
// UnsupportedCombination, which derives from it) is the framework's answer to bad input
// and is expected; any other exception escapes LLVMFuzzerTestOneInput, aborts the
// process and is a finding, as are sanitizer reports, timeouts and out-of-memory.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <dlfcn.h>
#include <unistd.h>

namespace reachgrasp_fuzz {

// The fuzzer's default input size is 4096 bytes (max_len); longer inputs (from a corpus
// or a regression file) are skipped so that one input cannot ask for unbounded work.
inline constexpr std::size_t kMaxInput = 4096;

// A directory of this process, removed at exit: the experiment and data files of each
// input are written here (one process runs one input at a time).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/reachgrasp_fuzz.XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_dir(), ignored);
    });
    return std::filesystem::path(pattern);
  }();
  return dir;
}

inline std::filesystem::path write_file(const std::string& name, std::string_view bytes) {
  const std::filesystem::path file = scratch_dir() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) std::abort();
  return file;
}

// Opens every plugin library of `dir` once, for good (RTLD_NODELETE): the framework
// still loads and releases them per input through Boost.DLL, but they are never
// unmapped. libFuzzer keeps pointers to the coverage counters of every instrumented
// library and crashes when one is unloaded. (The loader itself opens plugins with
// RTLD_NODELETE too, since glog/gflags under Ceres are not safe to unload; this keeps
// the targets independent of that choice.)
inline void keep_plugins_loaded(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".so" && dlopen(entry.path().c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE) == nullptr)
      std::abort();
}

inline std::string_view trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

inline std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto end = text.find('\n');
    lines.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

// Inputs skipped to keep every execution short (fuzz/README.md, F2 and F3, both fixed in
// the framework): `[object] points` above 100 000 (allowed up to 1 000 000, but slow to
// build), and object files under /dev, /proc, /sys, /run (refused or of odd content).
// `key_value` is "key = value" (an INI line, comment already removed) or
// "section.key=value" (a --set override).
inline constexpr std::uint64_t kMaxPoints = 100000;

inline bool too_many_points(std::string_view key, std::string_view value) {
  if (key != "points" && key != "object.points") return false;
  std::uint64_t n = 0;
  for (char c : value) {
    if (c < '0' || c > '9') continue;  // whatever the framework makes of the rest
    if (n > kMaxPoints) return true;
    n = n * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return n > kMaxPoints;
}

inline bool names_a_special_file(std::string_view text) {
  for (std::string_view special : {"/dev", "/proc", "/sys", "/run", "dev/", "proc/", "sys/", "fd/"})
    if (text.find(special) != std::string_view::npos) return true;
  return false;
}

// Whether one line of an experiment file or one override hits F2 or F3.
inline bool skip_entry(std::string_view line) {
  line = line.substr(0, line.find_first_of("#;"));
  const auto equals = line.find('=');
  if (equals == std::string_view::npos) return false;
  // The framework cuts a --set at its first '.', an INI line at its '='; both trimmed.
  std::string key(trim(line.substr(0, equals)));
  std::string_view value = trim(line.substr(equals + 1));
  std::string compact;
  for (char c : key)
    if (c != ' ' && c != '\t' && c != '\r') compact += c;
  return too_many_points(compact, value) || ((compact == "file" || compact == "object.file") && names_a_special_file(value));
}

}  // namespace reachgrasp_fuzz
