#include "seastrip/io/staged_files.hpp"
#include "seastrip/io/staged_signals.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <random>
#include <system_error>
#include <unistd.h>

#include "seastrip/core/error.hpp"

namespace seastrip::io {
namespace {

namespace fs = std::filesystem;

fs::path directory_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

fs::path temporary_beside(const fs::path& path) {
  std::random_device rd;
  return directory_of(path) / fmt::format(".{}.tmp-{:08x}", path.filename().string(), rd());
}

// What every target must be before anything is written for it.
void check_target(const fs::path& path) {
  const fs::path dir = directory_of(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(path.string(), "", fmt::format("cannot write: directory '{}' does not exist", dir.string()));
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "", "cannot write: it is a directory");
}

// The temporaries alive now, for the signal handler: fixed slots of
// heap-allocated C strings, claimed and released with atomic exchanges, so
// the handler reads them without a lock. A run stages a handful of files at a
// time; beyond the slots a temporary is simply not removed on a signal.
constexpr std::size_t kSlots = 256;
std::array<std::atomic<char*>, kSlots> live_temporaries{};

void register_temporary(const fs::path& tmp) noexcept {
  char* copy = strdup(tmp.c_str());
  if (copy == nullptr) return;
  for (auto& slot : live_temporaries) {
    char* expected = nullptr;
    if (slot.compare_exchange_strong(expected, copy)) return;
  }
  std::free(copy);
}

void unregister_temporary(const fs::path& tmp) noexcept {
  for (auto& slot : live_temporaries) {
    char* p = slot.load();
    if (p != nullptr && tmp.native() == p && slot.compare_exchange_strong(p, nullptr)) {
      std::free(p);
      return;
    }
  }
}

extern "C" void remove_temporaries_and_die(int sig) {
  for (auto& slot : live_temporaries)
    if (const char* p = slot.load(); p != nullptr) ::unlink(p);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void remove_temporaries_on_termination_signals() {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_die;
    sigemptyset(&action.sa_mask);
    sigaction(sig, &action, nullptr);
  }
}

StagedFiles::~StagedFiles() { discard(); }

void StagedFiles::discard() noexcept {
  std::error_code ignored;
  for (const Staged& s : staged_) {
    fs::remove(s.temporary, ignored);
    unregister_temporary(s.temporary);
  }
  staged_.clear();
}

fs::path StagedFiles::stage_path(const fs::path& target) {
  check_target(target);
  staged_.push_back({target, temporary_beside(target)});
  register_temporary(staged_.back().temporary);
  return staged_.back().temporary;
}

void StagedFiles::stage(const fs::path& target, std::string_view content) {
  const fs::path tmp = stage_path(target);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(target.string(), "", fmt::format("cannot write: {}", std::strerror(errno)));
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  if (!out) throw InputError(target.string(), "", "write failed (disk full?)");
}

std::vector<fs::path> StagedFiles::commit() {
  std::vector<fs::path> targets;
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    std::error_code ec;
    fs::rename(staged_[i].temporary, staged_[i].target, ec);
    if (ec) {
      // Renames within one directory fail only for a vanished directory or a
      // target turned into a directory meanwhile; drop what is left.
      const std::string target = staged_[i].target.string();
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
      discard();
      throw InputError(target, "", fmt::format("cannot write: {}", ec.message()));
    }
    unregister_temporary(staged_[i].temporary);
    targets.push_back(staged_[i].target);
  }
  staged_.clear();
  return targets;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  StagedFiles files;
  files.stage(path, content);
  files.commit();
}

void check_output_path(const fs::path& path) {
  if (path.filename().empty()) throw InputError(path.string(), "", "cannot write: no file name");
  check_target(path);
  const fs::path probe = temporary_beside(path);
  register_temporary(probe);
  bool ok = false;
  int error = 0;
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    ok = static_cast<bool>(out);
    error = errno;
  }
  std::error_code ec;
  fs::remove(probe, ec);
  unregister_temporary(probe);
  if (!ok) throw InputError(path.string(), "", fmt::format("cannot write: {}", std::strerror(error)));
}

}  // namespace seastrip::io
