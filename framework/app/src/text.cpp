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
}  // namespace reachgrasp::text
