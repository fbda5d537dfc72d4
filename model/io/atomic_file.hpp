// Files that appear whole or not at all: written under a temporary name in the target's own folder
// and renamed over the target when complete (rename(2) is atomic within one file system), so that
// an interrupted run, a crash or a second process writing the same file never leaves a torn file
// that looks whole.
//
//   io::AtomicFile out("results/points.csv");   // opens <folder>/.points.csv.<unique>.tmp
//   out.stream() << "index,value\n";
//   out.commit();                                // flushes, checks the stream, renames
//   // destroyed without commit(): the temporary file is removed, the target untouched
//
//   io::write_file_atomically("summary.txt", text);  // the same in one call
//
// Every failure (folder not writable, disk full, rename refused) throws std::runtime_error naming
// the target file.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace railvv::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target, std::ios::openmode mode = std::ios::out);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ostream& stream() { return out_; }
  // Flushes and closes the temporary file, then renames it over the target.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// A temporary name beside `target`, unique across processes and threads: the hidden
// ".<name>.<pid>.<counter>.tmp".
std::filesystem::path temporary_name_for(const std::filesystem::path& target);

}  // namespace railvv::io
