// The write rule: see sil/base/safe_write.hpp.
#include "sil/base/safe_write.hpp"

#include "sil/base/text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sil {

namespace {

constexpr std::size_t kNameKept = 200;  // characters of an output's name kept in its temporary's (NAME_MAX 255)

std::string errtext() { return std::strerror(errno); }

bool plain_name(const std::string& name) {
    return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
           name.find('\0') == std::string::npos;
}

// The parent directory and the last component of a path ("a/b/" -> "a", "b"; "x" -> ".", "x").
void split_path(const std::string& path, std::string* parent, std::string* name) {
    fs::path p = fs::path(path).lexically_normal();
    if (!p.empty() && p.filename().empty()) p = p.parent_path();  // a trailing '/'
    *name = p.filename().string();
    *parent = p.parent_path().string();
    if (parent->empty()) *parent = p.is_absolute() ? "/" : ".";
}

std::string random_tag() {
    static thread_local std::mt19937_64 gen{std::random_device{}() ^ (static_cast<std::uint64_t>(::getpid()) << 32)};
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(gen()));
    return buf;
}

// A fresh temporary beside `name` in the directory `dfd` (exclusive, no link followed).
int make_temp(int dfd, const std::string& name, const std::string& where, std::string* tmp) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        *tmp = "." + name.substr(0, kNameKept) + ".tmp-" + std::to_string(::getpid()) + "-" + random_tag();
        const int fd = ::openat(dfd, tmp->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) return fd;
        if (errno != EEXIST)
            throw std::runtime_error(where + ": cannot create a temporary file beside it: " + errtext());
    }
    throw std::runtime_error(where + ": no free temporary name beside it");
}

void write_all(int fd, const char* p, std::size_t n, const std::string& where) {
    while (n > 0) {
        const ssize_t k = ::write(fd, p, n);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) throw std::runtime_error(where + ": write error: " + errtext());
        p += k;
        n -= static_cast<std::size_t>(k);
    }
}

// Renames the temporary into place after checking `name` again; fsyncs the directory.
void rename_into_place(const OutputDir& dir, const std::string& tmp, const std::string& name, bool replace) {
    dir.check(name);
    const std::string where = dir.file_path(name);
    if (replace) {
        if (::renameat(dir.fd(), tmp.c_str(), dir.fd(), name.c_str()) != 0)
            throw std::runtime_error(where + ": cannot rename its temporary into place: " + errtext());
    } else if (::renameat2(dir.fd(), tmp.c_str(), dir.fd(), name.c_str(), RENAME_NOREPLACE) != 0) {
        if (errno == EEXIST) throw OutputRefused(where + ": exists; not replaced (nothing written there)");
        throw std::runtime_error(where + ": cannot rename its temporary into place: " + errtext());
    }
    (void)::fsync(dir.fd());
}

}  // namespace

std::vector<FileIdentity> input_identities(const std::vector<std::string>& inputs) {
    std::vector<FileIdentity> out;
    for (const std::string& p : inputs) {
        struct stat st {};
        if (p.empty() || ::stat(p.c_str(), &st) != 0) continue;
        out.push_back({static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino), p});
    }
    return out;
}

OutputDir::OutputDir(const std::string& path, const std::vector<std::string>& inputs, bool create)
    : path_(path), inputs_(input_identities(inputs)) {
    std::string parent, name;
    split_path(path, &parent, &name);
    const std::string shown = quoted_for_message(path, 4096);
    if (name.empty() || name == "." || name == "..") {  // ".", "/", "a/..": a directory named by what leads to it
        fd_ = ::open(path.empty() ? "." : path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd_ < 0) throw std::runtime_error(shown + ": cannot open the directory: " + errtext());
        return;
    }
    if (create) {
        std::error_code ec;
        fs::create_directories(parent, ec);  // the parents are followed: the user named them
        if (ec)
            throw std::runtime_error(quoted_for_message(parent, 4096) + ": cannot create directory: " + ec.message());
    }
    const int pfd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd < 0 && errno == ENOENT) throw OutputRefused(shown + ": no such directory");
    if (pfd < 0)
        throw std::runtime_error(quoted_for_message(parent, 4096) + ": cannot open the directory: " + errtext());
    try {
        if (create && ::mkdirat(pfd, name.c_str(), 0777) != 0 && errno != EEXIST)
            throw std::runtime_error(shown + ": cannot create directory: " + errtext());
        struct stat st {};
        if (::fstatat(pfd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
            if (errno == ENOENT) throw OutputRefused(shown + ": no such directory");
            throw std::runtime_error(shown + ": cannot stat: " + errtext());
        }
        if (S_ISLNK(st.st_mode))
            throw OutputRefused(shown + ": a symbolic link; an output directory is never reached through a link "
                                        "(name the directory it points to)");
        if (!S_ISDIR(st.st_mode)) throw OutputRefused(shown + ": exists and is not a directory");
        fd_ = ::openat(pfd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (fd_ < 0) {
            if (errno == ELOOP || errno == ENOTDIR)
                throw OutputRefused(shown + ": changed into a link or a file while it was opened");
            throw std::runtime_error(shown + ": cannot open the directory: " + errtext());
        }
    } catch (...) {
        ::close(pfd);
        throw;
    }
    ::close(pfd);
}

OutputDir::~OutputDir() {
    if (fd_ >= 0) ::close(fd_);
}

std::string OutputDir::file_path(const std::string& name) const { return (fs::path(path_) / name).string(); }

bool OutputDir::exists(const std::string& name) const {
    struct stat st {};
    return ::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
}

void OutputDir::check(const std::string& name) const {
    if (!plain_name(name))
        throw std::invalid_argument("output name '" + quoted_for_message(name, 256) + "' is not a plain file name");
    const std::string shown = quoted_for_message(file_path(name), 4096);
    struct stat st {};
    if (::fstatat(fd_, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
        if (errno == ENOENT) return;
        throw std::runtime_error(shown + ": cannot stat: " + errtext());
    }
    if (S_ISLNK(st.st_mode)) {
        char target[4096];
        const ssize_t n = ::readlinkat(fd_, name.c_str(), target, sizeof target - 1);
        const std::string to =
            n > 0 ? " to '" + quoted_for_message(std::string(target, static_cast<std::size_t>(n)), 4096) + "'" : "";
        throw OutputRefused(shown + ": a symbolic link" + to +
                            " that this program did not make: not followed, nothing written there (remove the link "
                            "or choose another output path)");
    }
    if (!S_ISREG(st.st_mode)) throw OutputRefused(shown + ": exists and is not a regular file: nothing written there");
    for (const FileIdentity& in : inputs_) {
        if (in.device == static_cast<std::uint64_t>(st.st_dev) && in.inode == static_cast<std::uint64_t>(st.st_ino)) {
            throw OutputRefused(shown + ": is one of this program's inputs ('" + quoted_for_message(in.path, 4096) +
                                "' resolves to it): an output never replaces what the program reads; nothing written "
                                "there");
        }
    }
}

void OutputDir::write_file(const std::string& name, const std::string& bytes, bool replace) const {
    check(name);
    if (!replace && exists(name))
        throw OutputRefused(file_path(name) + ": exists; not replaced (nothing written there)");
    std::string tmp;
    const std::string where = file_path(name);
    const int fd = make_temp(fd_, name, where, &tmp);
    try {
        write_all(fd, bytes.data(), bytes.size(), where);
        if (::fsync(fd) != 0) throw std::runtime_error(where + ": fsync error: " + errtext());
        if (::close(fd) != 0) throw std::runtime_error(where + ": close error: " + errtext());
    } catch (...) {
        (void)::unlinkat(fd_, tmp.c_str(), 0);
        throw;
    }
    try {
        rename_into_place(*this, tmp, name, replace);
    } catch (...) {
        (void)::unlinkat(fd_, tmp.c_str(), 0);
        throw;
    }
}

OutputFile::OutputFile(const std::string& path, const std::vector<std::string>& inputs, bool replace)
    : path_(path), replace_(replace) {
    std::string parent;
    split_path(path, &parent, &name_);
    if (!plain_name(name_)) throw OutputRefused(quoted_for_message(path, 4096) + ": names a directory, not a file");
    dir_.reset(new OutputDir(parent, inputs, false));  // its directory must exist: made by the caller if at all
    dir_->check(name_);
    if (!replace_ && dir_->exists(name_))
        throw OutputRefused(quoted_for_message(path, 4096) + ": exists; not replaced (nothing written there)");
    fd_ = make_temp(dir_->fd(), name_, path, &tmp_);
}

OutputFile::~OutputFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !tmp_.empty()) (void)::unlinkat(dir_->fd(), tmp_.c_str(), 0);
}

int OutputFile::release_fd() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
}

void OutputFile::write(const std::string& bytes) {
    if (fd_ < 0) throw std::logic_error("OutputFile::write after release_fd");
    write_all(fd_, bytes.data(), bytes.size(), path_);
}

void OutputFile::commit() {
    if (committed_) return;
    if (fd_ >= 0) {
        const int fd = fd_;
        fd_ = -1;
        const bool ok = ::fsync(fd) == 0;
        const std::string why = ok ? "" : errtext();
        if (::close(fd) != 0 || !ok)
            throw std::runtime_error(path_ + ": cannot finish writing: " + (ok ? errtext() : why));
    }
    rename_into_place(*dir_, tmp_, name_, replace_);
    committed_ = true;
}

void check_output_path(const std::string& path, const std::vector<std::string>& inputs) {
    std::string parent, name;
    split_path(path, &parent, &name);
    if (!plain_name(name)) throw OutputRefused(quoted_for_message(path, 4096) + ": names a directory, not a file");
    const OutputDir dir(parent, inputs, false);  // missing: refused, as OutputFile would
    dir.check(name);
}

void write_file_atomically(const std::string& path, const std::string& bytes, const std::vector<std::string>& inputs,
                           bool replace) {
    OutputFile f(path, inputs, replace);
    f.write(bytes);
    f.commit();
}

}  // namespace sil
