#include "renderer/core/temporary_file.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "renderer/core/errors.h"

namespace mapray {

namespace {

namespace fs = std::filesystem;

// The registry the signal handler reads: fixed slots, so that the handler neither allocates
// nor follows pointers another thread may free. A slot's path is read only while it is ready.
constexpr int kSlots = 32;
constexpr size_t kMaxPath = 4096;
enum SlotState : int { kFree = 0, kWriting = 1, kReady = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kMaxPath] = {};
};
Slot g_slots[kSlots];

int register_path(const std::string& path) {
  if (path.size() >= kMaxPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kReady);
    return i;
  }
  return -1;  // more temporaries at once than slots: that one is not removed on a signal
}

void unregister_path(int slot) {
  if (slot >= 0) g_slots[slot].state.store(kFree);
}

extern "C" void remove_temporaries_and_reraise(int signal_number) {
  for (Slot& slot : g_slots) {
    if (slot.state.load() == kReady) unlink(slot.path);  // async-signal-safe
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

void remove_quietly(const std::string& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

}  // namespace

void install_interrupt_cleanup() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&action.sa_mask);
    sigaction(signal_number, &action, nullptr);
  }
}

TemporaryFile::TemporaryFile(std::string path)
    : path_(std::move(path)), slot_(register_path(path_)) {}

TemporaryFile::~TemporaryFile() {
  if (!committed_) remove_quietly(path_);
  unregister_path(slot_);
}

void TemporaryFile::commit(const std::string& target) {
  std::error_code error;
  fs::rename(path_, target, error);
  if (error) {
    throw IoError(target, "cannot move " + path_ + " into place: " + error.message());
  }
  committed_ = true;
  unregister_path(slot_);
  slot_ = -1;
}

std::string OutputGroup::add(const std::string& target) {
  fs::path temporary(target);
  temporary.replace_filename(temporary.stem().string() + ".part" + temporary.extension().string());
  outputs_.push_back({target, std::make_unique<TemporaryFile>(temporary.string())});
  return outputs_.back().temporary->path();
}

void OutputGroup::commit() {
  for (Output& output : outputs_) output.temporary->commit(output.target);
}

}  // namespace mapray
