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
// A slot's path is written while kWriting, read by the handler only after it has moved the
// slot from kReady to kRemoving (so no thread can free and rewrite it meanwhile).
enum SlotState : int { kFree = 0, kWriting = 1, kReady = 2, kRemoving = 3 };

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
  if (slot < 0) return;
  int expected = kReady;
  // While the handler removes this slot's file (on another thread) the slot stays taken.
  while (!g_slots[slot].state.compare_exchange_weak(expected, kFree)) expected = kReady;
}

extern "C" void remove_temporaries_and_reraise(int signal_number) {
  for (Slot& slot : g_slots) {
    int expected = kReady;
    if (slot.state.compare_exchange_strong(expected, kRemoving)) unlink(slot.path);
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
    struct sigaction previous {};
    sigaction(signal_number, nullptr, &previous);
    // An ignored signal stays ignored (`nohup`, background jobs of a script).
    if (previous.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&action.sa_mask);
    sigaction(signal_number, &action, nullptr);
  }
}

std::string unique_temporary_name(const std::string& target, const std::string& tag) {
  static std::atomic<unsigned> counter{0};
  fs::path path(target);
  // The extension stays last: image writers choose the format from it.
  path.replace_filename(path.stem().string() + "." + std::to_string(getpid()) + "-" +
                        std::to_string(counter++) + "." + tag + path.extension().string());
  return path.string();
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
  outputs_.push_back(
      {target, std::make_unique<TemporaryFile>(unique_temporary_name(target, "part"))});
  return outputs_.back().temporary->path();
}

void OutputGroup::commit() {
  for (Output& output : outputs_) output.temporary->commit(output.target);
}

}  // namespace mapray
