// Safe file operations of a results directory: see sil/sweep/sweep_dir.hpp.
#include "sil/sweep/sweep_dir.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace sil {

namespace {

std::string errtext() { return std::strerror(errno); }

std::string parent_of(const std::string& path) {
    const std::string p = fs::path(path).parent_path().string();
    return p.empty() ? "." : p;
}

void fsync_dir(const std::string& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        (void)::fsync(fd);
        ::close(fd);
    }
}

void write_all(int fd, const char* p, std::size_t n, const std::string& path) {
    while (n > 0) {
        const ssize_t k = ::write(fd, p, n);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) throw std::runtime_error(path + ": write error: " + errtext());
        p += k;
        n -= static_cast<std::size_t>(k);
    }
}

// A new file created exclusively at the first free `base.<tag>-<n>`; returns its fd and name.
int create_fresh(const std::string& base, const std::string& tag, std::string* name) {
    for (int n = 1; n < 1000000; ++n) {
        *name = base + "." + tag + "-" + std::to_string(n);
        const int fd = ::open(name->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd >= 0) return fd;
        if (errno != EEXIST) throw std::runtime_error(*name + ": cannot create: " + errtext());
    }
    throw std::runtime_error(base + ": no free name " + base + "." + tag + "-<n>");
}

// A temporary file beside `path`, created exclusively, holding `bytes` (fsynced); returns its name.
std::string write_temp(const std::string& path, const std::string& bytes) {
    std::string tmp;
    const fs::path p(path);
    const int fd = create_fresh((p.parent_path() / ("." + p.filename().string())).string(), "tmp", &tmp);
    try {
        write_all(fd, bytes.data(), bytes.size(), tmp);
        if (::fsync(fd) != 0) throw std::runtime_error(tmp + ": fsync error: " + errtext());
    } catch (...) {
        ::close(fd);
        ::unlink(tmp.c_str());
        throw;
    }
    ::close(fd);
    return tmp;
}

}  // namespace

PathKind check_plain_file(const std::string& path) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return PathKind::Missing;
        throw std::runtime_error(path + ": cannot stat: " + errtext());
    }
    if (S_ISLNK(st.st_mode)) {
        throw ManifestMismatch(path +
                               " is a symbolic link; dock-sweep does not follow links in a results directory "
                               "(nothing was changed; put the file itself there, or use another --out directory)");
    }
    if (!S_ISREG(st.st_mode)) throw ManifestMismatch(path + " is not a regular file (nothing was changed)");
    return PathKind::Regular;
}

std::string read_small_file(const std::string& path, std::size_t max_bytes) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error(path + ": cannot open: " + errtext());
    std::string text;
    char buf[65536];
    while (true) {
        const ssize_t k = ::read(fd, buf, sizeof buf);
        if (k < 0 && errno == EINTR) continue;
        if (k < 0) {
            ::close(fd);
            throw std::runtime_error(path + ": read error: " + errtext());
        }
        if (k == 0) break;
        text.append(buf, static_cast<std::size_t>(k));
        if (text.size() > max_bytes) {
            ::close(fd);
            throw std::runtime_error(path + ": longer than " + std::to_string(max_bytes) + " bytes");
        }
    }
    ::close(fd);
    return text;
}

void create_file_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = write_temp(path, text);
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) != 0) {
        const std::string why = errtext();
        ::unlink(tmp.c_str());
        throw std::runtime_error(path + ": cannot create (" + why + ")");
    }
    fsync_dir(parent_of(path));
}

std::string move_to_fresh_name(const std::string& path, const std::string& tag) {
    for (int n = 1; n < 1000000; ++n) {
        const std::string name = path + "." + tag + "-" + std::to_string(n);
        if (::renameat2(AT_FDCWD, path.c_str(), AT_FDCWD, name.c_str(), RENAME_NOREPLACE) == 0) {
            fsync_dir(parent_of(path));
            return name;
        }
        if (errno != EEXIST) throw std::runtime_error(path + ": cannot move to " + name + ": " + errtext());
    }
    throw std::runtime_error(path + ": no free name " + path + "." + tag + "-<n>");
}

std::string copy_range_to_fresh_name(const std::string& path, std::int64_t offset, std::int64_t bytes,
                                     const std::string& tag) {
    const int in = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (in < 0) throw std::runtime_error(path + ": cannot open: " + errtext());
    std::string name;
    int out = -1;
    try {
        out = create_fresh(path, tag, &name);
        std::vector<char> buf(1 << 16);
        std::int64_t at = offset, left = bytes;
        while (left > 0) {
            const ssize_t k =
                ::pread(in, buf.data(), static_cast<std::size_t>(std::min<std::int64_t>(left, 1 << 16)), at);
            if (k < 0 && errno == EINTR) continue;
            if (k <= 0) throw std::runtime_error(path + ": read error while copying aside: " + errtext());
            write_all(out, buf.data(), static_cast<std::size_t>(k), name);
            at += k;
            left -= k;
        }
        if (::fsync(out) != 0) throw std::runtime_error(name + ": fsync error: " + errtext());
    } catch (...) {
        ::close(in);
        if (out >= 0) ::close(out);
        throw;
    }
    ::close(in);
    ::close(out);
    fsync_dir(parent_of(path));
    return name;
}

void replace_file(const std::string& path, const std::string& bytes) {
    const std::string tmp = write_temp(path, bytes);
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = errtext();
        ::unlink(tmp.c_str());
        throw std::runtime_error(path + ": cannot replace (" + why + ")");
    }
    fsync_dir(parent_of(path));
}

void truncate_file(const std::string& path, std::int64_t bytes) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error(path + ": cannot open to truncate: " + errtext());
    int rc = ::ftruncate(fd, static_cast<off_t>(bytes));
    int err = errno;
    if (rc == 0) {
        rc = ::fsync(fd);
        err = errno;
    }
    ::close(fd);
    if (rc != 0)
        throw std::runtime_error(path + ": cannot truncate to " + std::to_string(bytes) +
                                 " bytes: " + std::strerror(err));
}

int open_for_append(const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(path + ": cannot open for appending: " + errtext());
    return fd;
}

MappedFile::MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error(path + ": cannot open for reading: " + errtext());
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw std::runtime_error(path + ": not a regular file");
    }
    size_ = static_cast<std::size_t>(st.st_size);
    if (size_ > 0) {
        void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
        if (p == MAP_FAILED) {
            const std::string why = errtext();
            ::close(fd);
            throw std::runtime_error(path + ": cannot map for reading: " + why);
        }
        data_ = static_cast<const unsigned char*>(p);
    }
    ::close(fd);
}

MappedFile::~MappedFile() {
    if (data_ != nullptr) ::munmap(const_cast<unsigned char*>(data_), size_);
}

bool is_results_directory(const std::string& dir) {
    struct stat st {};
    for (const char* name : {"manifest.json", ".dock-sweep.lock"}) {
        if (::lstat((fs::path(dir) / name).c_str(), &st) == 0) return true;
    }
    return false;
}

DirLock::DirLock(const std::string& dir) : path_((fs::path(dir) / ".dock-sweep.lock").string()) {
    const std::string busy = dir + ": another dock-sweep is working in this directory";
    dir_fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (dir_fd_ < 0) throw std::runtime_error(dir + ": cannot open the directory: " + errtext());
    if (::flock(dir_fd_, LOCK_EX | LOCK_NB) == 0) {
        dir_locked_ = true;
    } else if (errno == EWOULDBLOCK) {
        ::close(dir_fd_);
        throw std::runtime_error(busy);
    }  // else a file system that does not lock directories: the lock file alone, checked
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        const std::string why = errtext();
        ::close(dir_fd_);
        throw std::runtime_error(path_ + ": cannot open: " + why);
    }
    struct stat st {};
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0 || ::fstat(fd_, &st) != 0) {
        ::close(fd_);
        ::close(dir_fd_);
        throw std::runtime_error(busy);
    }
    device_ = static_cast<std::uint64_t>(st.st_dev);
    inode_ = static_cast<std::uint64_t>(st.st_ino);
}

DirLock::~DirLock() {
    ::close(fd_);
    ::close(dir_fd_);
}

void DirLock::check_held() const {
    if (dir_locked_) return;  // the directory's own lock holds whatever happens to the file
    struct stat st {};
    if (::lstat(path_.c_str(), &st) != 0 || static_cast<std::uint64_t>(st.st_dev) != device_ ||
        static_cast<std::uint64_t>(st.st_ino) != inode_) {
        throw std::runtime_error(path_ + " was removed or replaced while this sweep worked (another dock-sweep may "
                                         "have started here): stopped before writing more; check the directory, then "
                                         "run the same command again");
    }
}

}  // namespace sil
