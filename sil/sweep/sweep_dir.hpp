// File operations of a results directory that never destroy bytes the sweep cannot prove it
// wrote: no symbolic links followed, new files created exclusively, old files moved to fresh
// names (never onto an existing one), damaged bytes copied aside before a file is cut, and an
// exclusive lock on the directory. docs/sweep.md, "What the sweep never does".
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace sil {

/// A results directory the sweep refuses to work in (a link, a file of another kind, a manifest
/// of another sweep, a results log that is not ours): nothing in it was changed.
class ManifestMismatch : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// What a path is, by lstat (links are not followed).
enum class PathKind { Missing, Regular, Other };

/// Missing or Regular; throws ManifestMismatch for a symbolic link or anything but a regular file
/// (the message says what it is and that nothing was changed).
PathKind check_plain_file(const std::string& path);

/// Reads a regular file of at most max_bytes (a longer one is refused unread); throws
/// std::runtime_error naming the file.
std::string read_small_file(const std::string& path, std::size_t max_bytes);

/// Creates `path` with `text` atomically: a temporary file created exclusively beside it, fsync,
/// then a rename that fails rather than replace an existing `path` (renameat2 RENAME_NOREPLACE),
/// fsync of the directory. Throws std::runtime_error.
void create_file_atomically(const std::string& path, const std::string& text);

/// Moves `path` to the first free name `path.<tag>-1`, `path.<tag>-2`, ... (RENAME_NOREPLACE, so an
/// earlier one is never overwritten) and returns that name. Throws std::runtime_error.
std::string move_to_fresh_name(const std::string& path, const std::string& tag);

/// Copies bytes [offset, offset + bytes) of `path` into a new file `path.<tag>-<n>` (created
/// exclusively, first free n, fsynced) and returns its name. Throws std::runtime_error.
std::string copy_range_to_fresh_name(const std::string& path, std::int64_t offset, std::int64_t bytes,
                                     const std::string& tag);

/// Replaces `path` (already copied aside) with `bytes`: temporary file, fsync, rename, fsync of
/// the directory. Throws std::runtime_error.
void replace_file(const std::string& path, const std::string& bytes);

/// Cuts a file to `bytes` (and fsyncs it); throws std::runtime_error on failure.
void truncate_file(const std::string& path, std::int64_t bytes);

/// Opens a results log for appending (created if missing, never through a link); returns the fd.
int open_for_append(const std::string& path);

/// A regular file mapped read-only (no link followed): the results log is read without a copy of
/// it in memory. Throws std::runtime_error naming the file.
class MappedFile {
  public:
    explicit MappedFile(const std::string& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    const unsigned char* data() const { return data_; }
    std::size_t size() const { return size_; }

  private:
    const unsigned char* data_ = nullptr;
    std::size_t size_ = 0;
};

/// True when `dir` is a sweep's results directory (it holds manifest.json or .dock-sweep.lock):
/// only the dock-sweep that holds its lock writes there.
bool is_results_directory(const std::string& dir);

/// An exclusive lock on a results directory for the life of the object (the kernel drops it when
/// the process dies, SIGKILL included): an flock on the directory itself, which holds whatever
/// happens to the files in it, and one on DIR/.dock-sweep.lock (what earlier dock-sweeps lock).
/// Throws std::runtime_error when another sweep holds either. Where the file system does not lock
/// directories, the lock file alone is the lock, and check_held() finds it removed or replaced.
class DirLock {
  public:
    explicit DirLock(const std::string& dir);
    ~DirLock();
    DirLock(const DirLock&) = delete;
    DirLock& operator=(const DirLock&) = delete;
    /// Throws std::runtime_error when the lock may no longer hold: the directory is not locked and
    /// the lock file was removed or replaced (another sweep may have started). Called before each
    /// write of results.
    void check_held() const;

  private:
    int dir_fd_ = -1;
    int fd_ = -1;
    bool dir_locked_ = false;
    std::string path_;
    std::uint64_t device_ = 0, inode_ = 0;
};

}  // namespace sil
