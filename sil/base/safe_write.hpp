// The write rule of every SIL program (docs/sweep.md, "The write rule"; the tools' twin is
// tools/src/libdock_tools/safe_write.py): a program writes only files it makes in this run. It
// never follows a symbolic link it did not make, never writes a file that one of its inputs
// resolves to, and replaces an output by writing a temporary file in the same directory and
// renaming it over the old one, so a reader sees the old file or the whole new one and bytes
// behind a link or a hard link are never touched.
//
// OutputDir opens the directory once (its last component must not be a link: O_DIRECTORY |
// O_NOFOLLOW); files are created (O_CREAT | O_EXCL | O_NOFOLLOW), checked (fstatat without
// following) and renamed relative to that descriptor. The destination is checked before the
// temporary is made and again just before the rename. Refusals throw OutputRefused (one line
// naming the path and the reason) and write nothing there.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sil {

/// An output path the write rule refuses: nothing was written there.
class OutputRefused : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// A file by device and inode (what a path resolves to), with the path it was named by.
struct FileIdentity {
    std::uint64_t device = 0;
    std::uint64_t inode = 0;
    std::string path;
};

/// The identities of the inputs that exist, their links followed.
std::vector<FileIdentity> input_identities(const std::vector<std::string>& inputs);

/// An output directory opened once; files are written relative to its descriptor.
class OutputDir {
  public:
    /// Opens `path` (created with its parents when missing and `create`). Throws OutputRefused
    /// when its last component is a link or not a directory, std::runtime_error on I/O errors.
    explicit OutputDir(const std::string& path, const std::vector<std::string>& inputs = {}, bool create = true);
    ~OutputDir();
    OutputDir(const OutputDir&) = delete;
    OutputDir& operator=(const OutputDir&) = delete;

    const std::string& path() const { return path_; }
    int fd() const { return fd_; }
    std::string file_path(const std::string& name) const;
    /// Throws OutputRefused when `name` may not be written: a symbolic link, not a regular file,
    /// or a file one of the inputs resolves to. A missing name passes.
    void check(const std::string& name) const;
    /// True when `name` exists (not following a link).
    bool exists(const std::string& name) const;
    /// Writes `bytes` to `name`: temporary, fsync, rename (over an existing regular file when
    /// `replace`, else refused if `name` exists), fsync of the directory.
    void write_file(const std::string& name, const std::string& bytes, bool replace = true) const;

  private:
    std::string path_;
    int fd_ = -1;
    std::vector<FileIdentity> inputs_;
};

/// A file being written under the rule: a fresh temporary beside it, renamed into place by
/// commit(). Destroyed uncommitted, it removes the temporary (the old file, if any, untouched).
class OutputFile {
  public:
    /// Checks `path` and creates its temporary (its directory must exist: OutputFile makes no
    /// directory; OutputDir does). `replace`: commit() may replace an existing regular file;
    /// otherwise an existing `path` is refused (then and at commit()).
    explicit OutputFile(const std::string& path, const std::vector<std::string>& inputs = {}, bool replace = true);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    const std::string& path() const { return path_; }
    /// The temporary's descriptor (still owned by this object unless released).
    int fd() const { return fd_; }
    /// Hands the descriptor to the caller (e.g. for fdopen), who closes it before commit().
    int release_fd();
    /// Writes all of `bytes` to the temporary; throws std::runtime_error.
    void write(const std::string& bytes);
    /// fsync (when the descriptor is still held), check again, rename into place, fsync of the
    /// directory. Throws OutputRefused / std::runtime_error (the temporary is removed).
    void commit();

  private:
    std::unique_ptr<OutputDir> dir_;
    std::string path_, name_, tmp_;
    int fd_ = -1;
    bool replace_ = true;
    bool committed_ = false;
};

/// What OutputFile checks, before anything is written and without creating anything: its
/// directory exists and its last component is not a link or a file of another kind, and the path
/// itself passes OutputDir::check. Throws OutputRefused.
void check_output_path(const std::string& path, const std::vector<std::string>& inputs = {});

/// OutputFile for one file: `bytes` written and committed.
void write_file_atomically(const std::string& path, const std::string& bytes,
                           const std::vector<std::string>& inputs = {}, bool replace = true);

}  // namespace sil
