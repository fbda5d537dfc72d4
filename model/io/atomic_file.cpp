#include "model/io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <system_error>

namespace railvv::io {

std::filesystem::path temporary_name_for(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  std::string name(1, '.');  // appended piecewise: GCC 12 warns (-Wrestrict) on "." + string
  name.append(target.filename().string()).append(".").append(std::to_string(::getpid()));
  name.append(".").append(std::to_string(counter++)).append(".tmp");
  return target.parent_path() / name;
}

AtomicFile::AtomicFile(std::filesystem::path target, std::ios::openmode mode)
    : target_(std::move(target)), temporary_(temporary_name_for(target_)) {
  out_.open(temporary_, mode | std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + target_.string() + " (temporary file " +
                                      temporary_.string() + " could not be created)");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void AtomicFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) {
    throw std::runtime_error("could not write " + target_.string() + " (disk full or not writable)");
  }
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) throw std::runtime_error("could not write " + target_.string() + ": " + ec.message());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content) {
  AtomicFile out(target, std::ios::binary);
  out.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  out.commit();
}

}  // namespace railvv::io
