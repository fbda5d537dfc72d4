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
// A program calls io::remove_temporaries_on_signals() once at the start of main(): a SIGINT or
// SIGTERM then also removes the temporary files still being written (the default action of those
// signals ends the process without running destructors), and ends the process as the signal would
// have. Without it an interrupted run leaves at most hidden ".*.tmp" files, never a torn target.
//
// Every failure (folder not writable, disk full, rename refused) throws an InputError naming the
// target file (model/io/input_error.hpp): the output path is the user's to change.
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

  // A writer that cannot use the stream (another program writing the file by name) writes
  // temporary() instead; commit() then renames what it wrote.
  std::ostream& stream() { return out_; }
  // Flushes and closes the temporary file, then renames it over the target.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  int signal_slot_ = -1;  // where remove_temporaries_on_signals() finds temporary_; -1: not listed
  std::ofstream out_;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// A temporary name beside `target`, unique across processes and threads: the hidden
// ".<name>.<pid>.<counter>.tmp".
std::filesystem::path temporary_name_for(const std::filesystem::path& target);

// Installs the SIGINT and SIGTERM handler that removes the pending temporary files, then lets the
// signal end the process. A signal the process ignores (a background job's SIGINT) stays ignored.
void remove_temporaries_on_signals();

}  // namespace railvv::io
