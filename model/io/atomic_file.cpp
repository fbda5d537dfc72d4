#include "model/io/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <climits>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "model/io/input_error.hpp"

namespace railvv::io {
namespace {

// The temporary files being written, where a signal handler can find them. This is the one piece
// of process-wide mutable state in the model, and it has to be: a SIGINT or SIGTERM ends the
// process without unwinding, so only a handler can remove the temporaries, and a handler reaches
// nothing but globals. It is built for the handler: fixed slots (no allocation), paths copied in
// whole before a slot is armed, and every change of a slot's state one atomic compare-and-swap, so
// that the handler unlinks only whole paths and only slots it has taken for itself. A file whose
// path is too long or that finds every slot taken is not listed: it can then leave a hidden
// temporary behind on a signal, never a torn target.
class PendingTemporaries {
 public:
  static constexpr int kSlots = 64;  // files written at once: a few per bench job

  int add(const std::filesystem::path& temporary) {
    const std::string& p = temporary.native();
    if (p.size() >= PATH_MAX) return -1;
    for (int i = 0; i < kSlots; ++i) {
      int expected = kFree;
      if (!slots_[i].state.compare_exchange_strong(expected, kFilling)) continue;
      std::memcpy(slots_[i].path, p.c_str(), p.size() + 1);
      slots_[i].state.store(kArmed);
      return i;
    }
    return -1;
  }

  // Called once the temporary is renamed or removed. Fails only while the handler holds the slot,
  // and then the process is ending anyway.
  void remove(int slot) {
    if (slot < 0) return;
    int expected = kArmed;
    slots_[slot].state.compare_exchange_strong(expected, kFree);
  }

  // Async-signal-safe: atomics on lock-free ints and unlink(2).
  void unlink_all() {
    for (Slot& s : slots_) {
      int expected = kArmed;
      if (s.state.compare_exchange_strong(expected, kUnlinking)) ::unlink(s.path);
    }
  }

 private:
  enum : int { kFree, kFilling, kArmed, kUnlinking };
  struct Slot {
    std::atomic<int> state{kFree};
    char path[PATH_MAX] = {};
  };
  static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free slot states");
  std::array<Slot, kSlots> slots_;
};

constinit PendingTemporaries pending;  // constinit: ready before any static object writes a file

// SA_RESETHAND has restored the default action on entry and the signal stays blocked until the
// handler returns: raising it again ends the process as the signal would have (exit status, core).
extern "C" void unlink_temporaries_and_reraise(int signal_number) {
  pending.unlink_all();
  ::raise(signal_number);
}

}  // namespace

std::filesystem::path temporary_name_for(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string name(1, '.');
  for (const std::string& part : {target.filename().string(), std::to_string(::getpid()), std::to_string(counter++)}) {
    name += part;
    name += '.';
  }
  name += "tmp";
  return target.parent_path() / name;
}

AtomicFile::AtomicFile(std::filesystem::path target, std::ios::openmode mode)
    : target_(std::move(target)), temporary_(temporary_name_for(target_)) {
  signal_slot_ = pending.add(temporary_);
  out_.open(temporary_, mode | std::ios::out | std::ios::trunc);
  if (!out_) {
    pending.remove(signal_slot_);
    throw InputError("cannot write " + target_.string() + " (temporary file " + temporary_.string() +
                             " could not be created)");
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
  pending.remove(signal_slot_);
}

void AtomicFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) {
    throw InputError("could not write " + target_.string() + " (disk full or not writable)");
  }
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) throw InputError("could not write " + target_.string() + ": " + ec.message());
  committed_ = true;
  pending.remove(signal_slot_);
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content) {
  AtomicFile out(target, std::ios::binary);
  out.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  out.commit();
}

void remove_temporaries_on_signals() {
  struct sigaction action {};
  action.sa_handler = unlink_temporaries_and_reraise;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  for (int signal_number : {SIGINT, SIGTERM}) {
    struct sigaction previous {};
    if (::sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler == SIG_DFL) {
      ::sigaction(signal_number, &action, nullptr);
    }
  }
}

}  // namespace railvv::io
