#pragma once
// The directory a command writes its outputs into (`run --out`), claimed before any work.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace reachgrasp {

// Claims `directory` for the outputs named `outputs` (plain file names):
// - creates it with its parents if absent; refuses (InputError, naming the directory and
//   why) one that is not a directory or cannot be written, and an output name that is a
//   directory there (it could not be replaced);
// - locks it against other runs for the lifetime of this object (flock on
//   DIR/.reachgrasp.lock): a second command on the same directory is refused, it does
//   not wait;
// - removes the temporary files that commands killed while writing left there.
// commit() then writes a set of files, each to a new temporary file with an unpredictable
// name opened with O_CREAT | O_EXCL (a planted file or symbolic link is never opened, and
// nothing outside the directory is written), then renames them into place, so a reader
// sees each file complete or not at all, and deletes the declared outputs the set does
// not hold (an old figure.svg when no figure is asked for). A write error (a full disk)
// throws InputError naming the file, after removing every temporary file.
class OutputDirectory {
 public:
  OutputDirectory(std::filesystem::path directory, std::vector<std::string> outputs);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::filesystem::path& path() const { return directory_; }
  // (file name, content) pairs; every name must be one of the declared outputs.
  void commit(const std::vector<std::pair<std::string, std::string>>& files);

 private:
  std::filesystem::path directory_;
  std::vector<std::string> outputs_;
  int lock_ = -1;
};

// The default output directory `parent/<stem of file>`, refused (InputError) when the
// stem names no directory of its own ("", "." or "..").
std::filesystem::path default_output_directory(const std::filesystem::path& parent, const std::filesystem::path& file);

}  // namespace reachgrasp
