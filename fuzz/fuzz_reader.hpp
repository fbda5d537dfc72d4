// The part every fuzz target shares: hand libFuzzer's bytes to one reader of outside data and
// decide what counts as a finding. A reader's documented error exceptions (the ones whose message
// names the file, line and key) are valid outcomes; any other exception escapes
// LLVMFuzzerTestOneInput and aborts the run, as do crashes, sanitizer reports, leaks and hangs.
//
//   extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
//     return railvv::fuzz::read_file<geometry::SectionError>(data, size, ".csv",
//         [](const std::filesystem::path& p) { geometry::read_wheelset_section(p); });
//   }
//   ... railvv::fuzz::read_text<deck::DeckError>(data, size, [](std::string_view t) { ... });
//
// Readers that take a path get the bytes through a scratch file in the system temporary folder,
// one per process (libFuzzer's -jobs/-fork workers run side by side) and per extension, because
// the extension chooses the format; it is overwritten for every input and removed at exit.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace railvv::fuzz {

class ScratchFile {
 public:
  explicit ScratchFile(std::string_view extension)
      : path_(std::filesystem::temp_directory_path() /
              ("railvv-fuzz-" + std::to_string(::getpid()) + "-input" + std::string(extension))) {}
  ~ScratchFile() {
    std::error_code ignored;  // a file left in the temporary folder is only untidy
    std::filesystem::remove(path_, ignored);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) throw std::runtime_error("fuzz: cannot write the scratch file " + path_.string());
    return path_;
  }

 private:
  std::filesystem::path path_;
};

// Calls `reader` and treats the exceptions listed in Accepted as valid outcomes.
template <class... Accepted, class Reader>
int accept(Reader&& reader) {
  try {
    reader();
  } catch (const std::exception& e) {
    if (!(dynamic_cast<const Accepted*>(&e) || ...)) throw;
  }
  return 0;
}

// The bytes as a file named *`extension`, for a reader that takes a path.
template <class... Accepted, class Reader>
int read_file(const std::uint8_t* data, std::size_t size, std::string_view extension, Reader&& reader) {
  static const ScratchFile file(extension);
  const std::filesystem::path& path = file.write(data, size);
  return accept<Accepted...>([&] { reader(path); });
}

// The bytes as text, for a reader that parses a string.
template <class... Accepted, class Reader>
int read_text(const std::uint8_t* data, std::size_t size, Reader&& reader) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return accept<Accepted...>([&] { reader(text); });
}

}  // namespace railvv::fuzz
