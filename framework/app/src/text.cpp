#include "text.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "reachgrasp/error.hpp"

namespace reachgrasp::text {

std::string read_text_file(const std::filesystem::path& file, const std::string& what, std::uintmax_t max_bytes,
                           const StopToken& stop) {
  const std::string name = file.string();
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below).
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) throw InputError(name + ": no such file; expected the " + what);
    throw InputError(name + ": cannot read the " + what + ": " + std::strerror(errno));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat status {};
  if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode))
    throw InputError(name + ": is not a regular file (a directory, device or pipe); expected the " + what);
  if (static_cast<std::uintmax_t>(status.st_size) > max_bytes)
    throw InputError(name + ": " + std::to_string(status.st_size) + " bytes, more than the " + std::to_string(max_bytes) +
                     " allowed for the " + what);
  std::string content(static_cast<std::size_t>(status.st_size), '\0');
  std::size_t read_so_far = 0;
  constexpr std::size_t kChunk = std::size_t{16} << 20;
  while (read_so_far < content.size()) {
    stop_if_requested(stop, name);
    const ssize_t got = ::read(fd, content.data() + read_so_far, std::min(kChunk, content.size() - read_so_far));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError(name + ": cannot read the " + what + ": " + std::strerror(errno));
    if (got == 0) break;  // shrank while being read
    read_so_far += static_cast<std::size_t>(got);
  }
  content.resize(read_so_far);
  return content;
}

std::vector<KeyValue> read_key_values(const std::string& content, const std::string& name,
                                      const std::function<void(const std::string&, const std::string&)>& on_section) {
  std::istringstream in(content);
  std::vector<KeyValue> entries;
  std::string section;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string origin = name + ":" + std::to_string(number);
    line = trim(line.substr(0, line.find_first_of("#;")));
    if (line.empty()) continue;
    if (line.front() == '[' && on_section) {
      if (line.back() != ']') throw InputError(origin + ": expected a section header like [object], got '" + line + "'");
      section = trim(line.substr(1, line.size() - 2));
      on_section(section, origin);
      continue;
    }
    const auto equals = line.find('=');
    if (equals == std::string::npos) throw InputError(origin + ": expected 'key = value', got '" + line + "'");
    KeyValue entry{section, trim(line.substr(0, equals)), trim(line.substr(equals + 1)), origin};
    if (entry.key.empty()) throw InputError(origin + ": missing key before '='");
    entries.push_back(std::move(entry));
  }
  return entries;
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const auto lower = [](std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
  };
  const std::string a = lower(name);
  // Optimal string alignment distance, row by row.
  const auto distance = [&](const std::string& b) {
    std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + (a[i - 1] != b[j - 1])});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before[j - 2] + 1);
      }
      before.swap(previous);
      previous.swap(row);
    }
    return previous[b.size()];
  };
  const std::size_t limit = std::max<std::size_t>(1, name.size() / 3);
  const std::string* best = nullptr;
  std::size_t best_distance = limit + 1;
  for (const std::string& candidate : candidates)
    if (const std::size_t d = distance(lower(candidate)); d < best_distance) best = &candidate, best_distance = d;
  return best ? " (did you mean '" + *best + "'?)" : "";
}

}  // namespace reachgrasp::text
