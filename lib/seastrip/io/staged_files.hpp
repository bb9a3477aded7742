#pragma once
// The one way seastrip writes output files: every file is staged under a
// temporary name beside its target (".<name>.tmp-<random>", the same
// directory, so the final rename is atomic), and only when all of them are
// complete are they renamed into place together. A failure before the commit
// (a write error, an exception in the code that fills them, a full disk)
// removes every temporary and leaves the targets as they were: no half-written
// file and no partial set (WAMIT's .1 .3 .4 .hst .frc, one netCDF file per
// speed, the CSV tables).

#include <filesystem>
#include <string_view>
#include <vector>

namespace seastrip::io {

class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  // Discards whatever was staged and not committed.
  ~StagedFiles();

  // Stages `content` for `target`. Throws InputError naming the target when
  // its directory does not exist, it is a directory, or the write fails.
  void stage(const std::filesystem::path& target, std::string_view content);
  // The temporary path for `target`, for a library that writes its own file
  // (netCDF): the caller writes it there, and commit() renames it. The target
  // is checked as for stage().
  std::filesystem::path stage_path(const std::filesystem::path& target);

  // Renames every staged file onto its target, in the order staged; returns
  // the targets. Throws InputError naming the target whose rename failed
  // (those not yet renamed are discarded).
  std::vector<std::filesystem::path> commit();

 private:
  struct Staged {
    std::filesystem::path target, temporary;
  };
  void discard() noexcept;
  std::vector<Staged> staged_;
};

// One file through StagedFiles.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Checks, before any output, that `path`'s directory exists and is writable
// (by creating and removing a probe file: permissions, read-only mounts and
// ACLs are only known by trying) and `path` is not a directory. Throws
// InputError naming the path. A command calls it for every target before its
// computation starts, so a bad path fails at once, not after the run.
void check_output_path(const std::filesystem::path& path);

}  // namespace seastrip::io
