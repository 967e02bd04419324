#include "reachgrasp/output_directory.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "reachgrasp/error.hpp"

namespace reachgrasp {
namespace {

namespace fs = std::filesystem;

const std::string kLockName = ".reachgrasp.lock";
const std::string kTemporaryMark = ".reachgrasp-";  // ".NAME.reachgrasp-XXXXXX"

std::string errno_text(int error) { return std::strerror(error); }

// Whether `entry` is a temporary file of one of `outputs`: this version's
// ".NAME.reachgrasp-XXXXXX" or an earlier version's ".NAME.tmpPID".
bool is_temporary_of(const std::string& entry, const std::vector<std::string>& outputs) {
  for (const std::string& name : outputs) {
    const std::string stem = "." + name;
    if (entry.rfind(stem, 0) != 0) continue;
    const std::string rest = entry.substr(stem.size());
    if (rest.size() == kTemporaryMark.size() + 6 && rest.rfind(kTemporaryMark, 0) == 0) return true;
    if (rest.size() > 4 && rest.rfind(".tmp", 0) == 0 &&
        std::all_of(rest.begin() + 4, rest.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return true;
  }
  return false;
}

// Writes all of `content` to `fd`; false with errno set on failure.
bool write_all(int fd, const std::string& content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return true;
}

}  // namespace

OutputDirectory::OutputDirectory(fs::path directory, std::vector<std::string> outputs)
    : directory_(std::move(directory)), outputs_(std::move(outputs)) {
  const std::string where = "output directory " + directory_.string();
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error) throw InputError(where + ": cannot create it: " + error.message());
  if (!fs::is_directory(directory_, error)) throw InputError(where + ": not a directory");
  lock_ = ::open((directory_ / kLockName).c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (lock_ < 0) throw InputError(where + ": cannot write there: " + errno_text(errno));
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    ::close(lock_);
    lock_ = -1;
    if (why == EWOULDBLOCK)
      throw InputError(where + ": another reachgrasp command is writing there (" + kLockName +
                       " is locked); wait for it or give another --out");
    throw InputError(where + ": cannot lock it: " + errno_text(why));
  }
  for (const std::string& name : outputs_)
    if (fs::is_directory(fs::symlink_status(directory_ / name, error)))
      throw InputError(where + ": " + name + " there is a directory; it cannot be replaced by the output file");
  // What commands killed while writing left behind (no command writes here but this one).
  for (const fs::directory_entry& entry : fs::directory_iterator(directory_, error))
    if (is_temporary_of(entry.path().filename().string(), outputs_) && !entry.is_directory(error))
      fs::remove(entry.path(), error);
}

OutputDirectory::~OutputDirectory() {
  if (lock_ >= 0) ::close(lock_);
}

void OutputDirectory::commit(const std::vector<std::pair<std::string, std::string>>& files) {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  std::vector<std::pair<std::string, fs::path>> staged;  // temporary, final
  const auto fail = [&](const fs::path& file, int error) {
    for (const auto& [temporary, final_path] : staged) ::unlink(temporary.c_str());
    throw InputError(file.string() + ": cannot write it: " + errno_text(error) + " (no output written)");
  };
  for (const auto& [name, content] : files) {
    if (std::find(outputs_.begin(), outputs_.end(), name) == outputs_.end())
      throw std::logic_error("OutputDirectory: '" + name + "' is not a declared output");
    const fs::path final_path = directory_ / name;
    std::string temporary = (directory_ / ("." + name + kTemporaryMark + "XXXXXX")).string();
    const int fd = ::mkostemp(temporary.data(), O_CLOEXEC);
    if (fd < 0) fail(final_path, errno);
    staged.emplace_back(temporary, final_path);
    const bool written = write_all(fd, content) && ::fchmod(fd, 0666 & ~mask) == 0;
    const int error = errno;
    if (::close(fd) != 0 && written) fail(final_path, errno);
    if (!written) fail(final_path, error);
  }
  for (std::size_t k = 0; k < staged.size(); ++k)
    if (std::rename(staged[k].first.c_str(), staged[k].second.c_str()) != 0) {
      const int error = errno;
      staged.erase(staged.begin(), staged.begin() + static_cast<long>(k));
      fail(staged.front().second, error);
    }
  for (const std::string& name : outputs_)
    if (std::none_of(files.begin(), files.end(), [&](const auto& file) { return file.first == name; }))
      if (::unlink((directory_ / name).c_str()) != 0 && errno != ENOENT)
        throw InputError((directory_ / name).string() + ": cannot remove the output of an earlier run: " +
                         errno_text(errno));
}

fs::path default_output_directory(const fs::path& parent, const fs::path& file) {
  const fs::path stem = file.stem();
  if (stem.empty() || stem == "." || stem == "..")
    throw InputError(file.string() + ": its name gives no output directory of its own; give --out");
  return parent / stem;
}

}  // namespace reachgrasp
