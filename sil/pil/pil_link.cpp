// The processor-in-the-loop link: see sil/pil/pil_link.hpp and docs/pil.md.
#include "sil/pil/pil_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace sil {

namespace {

using Clock = std::chrono::steady_clock;

std::string errno_text(const std::string& what) { return what + ": " + std::strerror(errno); }

int remaining_ms(Clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return left > 0 ? static_cast<int>(left) : 0;
}

// The executable QEMU is: a path with a '/' as given, otherwise the first match in PATH.
std::string resolve_executable(const std::string& name) {
    if (name.find('/') != std::string::npos) {
        return (access(name.c_str(), X_OK) == 0) ? name : std::string();
    }
    const char* path = std::getenv("PATH");
    std::string dirs = (path != nullptr) ? path : "/usr/bin:/bin";
    std::size_t pos = 0;
    while (pos <= dirs.size()) {
        const std::size_t colon = dirs.find(':', pos);
        const std::string dir = dirs.substr(pos, colon == std::string::npos ? std::string::npos : colon - pos);
        const std::string cand = (dir.empty() ? "." : dir) + "/" + name;
        if (access(cand.c_str(), X_OK) == 0) {
            return cand;
        }
        if (colon == std::string::npos) {
            break;
        }
        pos = colon + 1;
    }
    return std::string();
}

// A copy of fd at or above `at_least`, close-on-exec (so that dup2 into 0..3 cannot clobber it).
int high_fd(int fd, int at_least) { return fcntl(fd, F_DUPFD_CLOEXEC, at_least); }

// In the child between fork and exec: only async-signal-safe calls.
[[noreturn]] void child_exec(const char* exe, char* const* argv, int sock, int err, int report, pid_t parent) {
    // QEMU dies with the thread that started it, even if that thread never reaches stop().
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) {
        _exit(127);
    }
    const int null_fd = open("/dev/null", O_RDWR);  // closed below unless it is 0..3
    if (null_fd < 0 || dup2(null_fd, 0) < 0 || dup2(null_fd, 1) < 0 || dup2(err, 2) < 0 || dup2(sock, 3) < 0) {
        const int e = errno;
        (void)!write(report, &e, sizeof e);
        _exit(127);
    }
    // Every other descriptor the process had (other threads may have opened files without
    // O_CLOEXEC) is closed; `report` is close-on-exec and tells the parent about a failed exec.
    struct rlimit lim {};
    const long max_fd = (getrlimit(RLIMIT_NOFILE, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
                            ? static_cast<long>(lim.rlim_cur)
                            : 65536L;
    if (syscall(SYS_close_range, 4u, static_cast<unsigned>(report) - 1u, 0u) != 0 ||
        syscall(SYS_close_range, static_cast<unsigned>(report) + 1u, ~0u, 0u) != 0) {
        for (long fd = 4; fd < max_fd; ++fd) {
            if (fd != report) {
                (void)close(static_cast<int>(fd));
            }
        }
    }
    execv(exe, argv);
    const int e = errno;
    (void)!write(report, &e, sizeof e);
    _exit(127);
}

}  // namespace

PilEndpoint default_pil_endpoint() {
    PilEndpoint ep;
    ep.firmware_path = LIBDOCK_PIL_FIRMWARE_DEFAULT;
    ep.qemu_path = LIBDOCK_QEMU_DEFAULT;
    return ep;
}

std::string firmware_image_problem(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return errno_text("cannot be read");
    if (!S_ISREG(st.st_mode)) return S_ISDIR(st.st_mode) ? "is a directory, not an ELF file" : "is not a regular file";
    // ELF header (System V ABI): magic, class 1 (32-bit), data 1 (little-endian), e_type 2
    // (executable) at byte 16, e_machine 40 (ARM) at byte 18, both little-endian 16-bit
    unsigned char h[20] = {};
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    const ssize_t n = fd >= 0 ? ::read(fd, h, sizeof h) : -1;
    if (fd >= 0) ::close(fd);
    if (n != static_cast<ssize_t>(sizeof h) || std::memcmp(h,
                                                           "\x7f"
                                                           "ELF",
                                                           4) != 0)
        return "is not an ELF file";
    if (h[4] != 1 || h[5] != 1) return "is not a 32-bit little-endian ELF file (a Cortex-M image is)";
    if ((h[16] | h[17] << 8) != 2) return "is not an ELF executable (an object file or a library?)";
    if ((h[18] | h[19] << 8) != 40) return "is an ELF file for another machine than ARM";
    return "";
}

void check_pil_endpoint(const PilEndpoint& ep) {
    const auto bad = [](const std::string& what) { throw std::invalid_argument("PIL: " + what); };
    if (ep.firmware_path.empty()) {
        bad("no firmware image given");
    }
    if (access(ep.firmware_path.c_str(), R_OK) != 0) {
        bad(errno_text("firmware image " + ep.firmware_path));
    }
    const std::string why = firmware_image_problem(ep.firmware_path);
    if (!why.empty()) bad("firmware image " + ep.firmware_path + " " + why);
    if (resolve_executable(ep.qemu_path).empty()) {
        bad("QEMU executable '" + ep.qemu_path + "' not found (Debian: qemu-system-arm)");
    }
    if (ep.icount_shift < 0 || ep.icount_shift > 10) {
        bad("icount shift must be 0..10 (got " + std::to_string(ep.icount_shift) + ")");
    }
    for (const int ms : {ep.startup_timeout_ms, ep.reply_timeout_ms, ep.stop_timeout_ms}) {
        if (ms < 1 || ms > 600000) {
            bad("timeouts must be 1..600000 ms (got " + std::to_string(ms) + ")");
        }
    }
    if (ep.inject_fault > PIL_FAULT_LAST) {
        bad("unknown fault " + std::to_string(ep.inject_fault) + " to inject");
    }
}

PilLink::PilLink(const PilEndpoint& endpoint) : ep_(endpoint) {
    try {
        start();
    } catch (...) {
        kill_now();  // no destructor runs for a constructor that throws
        throw;
    }
}

PilLink::~PilLink() { stop(); }

double PilLink::instructions_per_count() const {
    if (hello_.counter_kind != PIL_COUNTER_SYSTICK_TICKS || hello_.core_clock_hz == 0) {
        return 0.0;
    }
    // Under -icount shift=s one instruction advances virtual time by 2^s ns; SysTick counts the
    // core clock in virtual time, so one instruction is clock * 2^s / 1e9 counts.
    return 1e9 / (static_cast<double>(hello_.core_clock_hz) * std::ldexp(1.0, ep_.icount_shift));
}

void PilLink::start() {
    const auto t0 = Clock::now();
    try {
        check_pil_endpoint(ep_);
    } catch (const std::invalid_argument& e) {
        throw PilError(PilFailure::Startup, e.what());
    }
    const std::string exe = resolve_executable(ep_.qemu_path);

    int sv[2] = {-1, -1};
    int errp[2] = {-1, -1};
    int rep[2] = {-1, -1};
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
        throw PilError(PilFailure::Startup, errno_text("PIL: socketpair"));
    }
    if (pipe2(errp, O_CLOEXEC) != 0 || pipe2(rep, O_CLOEXEC) != 0) {
        const std::string msg = errno_text("PIL: pipe");
        for (int fd : {sv[0], sv[1], errp[0], errp[1]}) {
            if (fd >= 0) {
                close(fd);
            }
        }
        throw PilError(PilFailure::Startup, msg);
    }
    // The child's ends, moved above 0..3 so that the dup2s in the child cannot overwrite them.
    const int c_sock = high_fd(sv[1], 10);
    const int c_err = high_fd(errp[1], 10);
    const int c_rep = high_fd(rep[1], 10);
    close(sv[1]);
    close(errp[1]);
    close(rep[1]);

    // UART0 on fd 3 (the socket chardev takes a connected socket); no monitor, display, network
    // or default devices; -icount makes virtual time count instructions (docs/pil.md).
    const std::vector<std::string> args = {exe,
                                           "-M",
                                           ep_.machine,
                                           "-cpu",
                                           "cortex-m4",
                                           "-nodefaults",
                                           "-no-user-config",
                                           "-display",
                                           "none",
                                           "-monitor",
                                           "none",
                                           "-net",
                                           "none",
                                           "-chardev",
                                           "socket,id=pil,fd=3",
                                           "-serial",
                                           "chardev:pil",
                                           "-icount",
                                           "shift=" + std::to_string(ep_.icount_shift),
                                           "-kernel",
                                           ep_.firmware_path};
    std::vector<char*> argv;
    for (const std::string& a : args) {
        argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);

    const pid_t parent = getpid();
    const pid_t pid = (c_sock >= 0 && c_err >= 0 && c_rep >= 0) ? fork() : -1;
    if (pid == 0) {
        child_exec(exe.c_str(), argv.data(), c_sock, c_err, c_rep, parent);
    }
    const int fork_errno = errno;
    for (int fd : {c_sock, c_err, c_rep}) {
        if (fd >= 0) {
            close(fd);
        }
    }
    sock_ = sv[0];
    err_fd_ = errp[0];
    if (pid < 0) {
        close(rep[0]);
        errno = fork_errno;
        fail(PilFailure::Startup, errno_text("PIL: starting QEMU"));
    }
    pid_ = pid;

    // The exec report: EOF once exec succeeded (close-on-exec), an errno if it failed.
    const auto deadline = t0 + std::chrono::milliseconds(ep_.startup_timeout_ms);
    int exec_errno = 0;
    struct pollfd pf {
        rep[0], POLLIN, 0
    };
    const int pr = poll(&pf, 1, remaining_ms(deadline));
    const ssize_t got = (pr > 0) ? read(rep[0], &exec_errno, sizeof exec_errno) : -1;
    close(rep[0]);
    if (pr == 0) {
        fail(PilFailure::Startup, "PIL: QEMU did not start within " + std::to_string(ep_.startup_timeout_ms) + " ms");
    }
    if (got == static_cast<ssize_t>(sizeof exec_errno)) {
        errno = exec_errno;
        fail(PilFailure::Startup, errno_text("PIL: cannot run " + exe));
    }
    (void)fcntl(err_fd_, F_SETFL, O_NONBLOCK);

    pil::Frame f;
    try {
        f = request(PIL_MSG_HELLO, pil::hello_payload(), PIL_LEN_HELLO_REPLY, std::max(1, remaining_ms(deadline)));
    } catch (const PilError& e) {
        throw PilError(PilFailure::Startup, e.what());  // QEMU is gone already (fail() killed it)
    }
    hello_ = pil::decode_hello_reply(f.payload);
    if (hello_.version != PIL_PROTOCOL_VERSION) {
        fail(PilFailure::Startup, "PIL: firmware speaks protocol version " + std::to_string(hello_.version) +
                                      ", the link " + std::to_string(PIL_PROTOCOL_VERSION));
    }
}

std::string PilLink::qemu_stderr() {
    std::string text;
    if (err_fd_ >= 0) {
        char buf[4096];
        ssize_t n = 0;
        while ((n = read(err_fd_, buf, sizeof buf)) > 0 && text.size() < 16384) {
            text.append(buf, static_cast<std::size_t>(n));
        }
    }
    // One line: the first message that is not QEMU's note about the board's unconnected NIC.
    std::string out;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        const std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
        pos = (nl == std::string::npos) ? text.size() : nl + 1;
        if (!line.empty() && line.find("has no peer") == std::string::npos) {
            out = line;
            break;
        }
    }
    return out;
}

void PilLink::kill_now() {
    if (pid_ > 0) {
        (void)kill(pid_, SIGKILL);
        int status = 0;
        while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
        pid_ = -1;
    }
    if (sock_ >= 0) {
        close(sock_);
        sock_ = -1;
    }
    if (err_fd_ >= 0) {
        close(err_fd_);
        err_fd_ = -1;
    }
}

void PilLink::fail(PilFailure f, const std::string& what) {
    // QEMU's last words (after it exited, all of them are in the pipe).
    std::string why = what;
    if (pid_ > 0) {
        // A closed link usually means QEMU is exiting: give it a moment to say why.
        const auto deadline = Clock::now() + std::chrono::milliseconds(f == PilFailure::Closed ? 500 : 0);
        int status = 0;
        pid_t w = 0;
        while ((w = waitpid(pid_, &status, WNOHANG)) == 0 && Clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        if (w == pid_) {
            pid_ = -1;
            if (WIFEXITED(status)) {
                why += " (QEMU exited with status " + std::to_string(WEXITSTATUS(status)) + ")";
            } else if (WIFSIGNALED(status)) {
                why += " (QEMU killed by signal " + std::to_string(WTERMSIG(status)) + ")";
            }
        }
    }
    const std::string qemu = qemu_stderr();
    if (!qemu.empty()) {
        why += ": " + qemu;
    }
    kill_now();
    throw PilError(f, why);
}

void PilLink::stop() {
    if (pid_ > 0) {
        if (sock_ >= 0) {
            close(sock_);
            sock_ = -1;
        }
        (void)kill(pid_, SIGTERM);
        const auto deadline = Clock::now() + std::chrono::milliseconds(ep_.stop_timeout_ms);
        int status = 0;
        while (true) {
            const pid_t w = waitpid(pid_, &status, WNOHANG);
            if (w == pid_ || (w < 0 && errno != EINTR)) {
                pid_ = -1;
                break;
            }
            if (Clock::now() >= deadline) {
                break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }
    kill_now();
}

void PilLink::send(const std::vector<std::uint8_t>& bytes, int timeout_ms) {
    if (sock_ < 0) {
        throw PilError(PilFailure::Closed, "PIL: the link is stopped");
    }
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    std::size_t off = 0;
    while (off < bytes.size()) {
        const ssize_t n = ::send(sock_, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n > 0) {
            off += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            struct pollfd pf {
                sock_, POLLOUT, 0
            };
            const int pr = poll(&pf, 1, remaining_ms(deadline));
            if (pr == 0) {
                fail(PilFailure::Timeout,
                     "PIL: firmware did not take a request within " + std::to_string(timeout_ms) + " ms");
            }
            if (pr < 0 && errno != EINTR) {
                fail(PilFailure::Io, errno_text("PIL: poll"));
            }
            continue;
        }
        fail((errno == EPIPE || errno == ECONNRESET) ? PilFailure::Closed : PilFailure::Io,
             errno_text("PIL: sending to QEMU"));
    }
}

pil::Frame PilLink::receive(int timeout_ms, const std::string& waiting_for) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    pil::Frame f;
    while (true) {
        try {
            if (reader_.next(f)) {
                return f;
            }
        } catch (const PilError& e) {
            fail(e.failure(), std::string(e.what()) + " (waiting for " + waiting_for + ")");
        }
        struct pollfd pf {
            sock_, POLLIN, 0
        };
        const int pr = poll(&pf, 1, remaining_ms(deadline));
        if (pr == 0) {
            fail(PilFailure::Timeout, "PIL: no " + waiting_for + " within " + std::to_string(timeout_ms) + " ms");
        }
        if (pr < 0) {
            if (errno == EINTR) {
                continue;
            }
            fail(PilFailure::Io, errno_text("PIL: poll"));
        }
        std::uint8_t buf[512];
        const ssize_t n = ::recv(sock_, buf, sizeof buf, 0);
        if (n == 0) {
            fail(PilFailure::Closed, "PIL: QEMU closed the serial link while waiting for " + waiting_for);
        }
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN) {
                continue;
            }
            fail(errno == ECONNRESET ? PilFailure::Closed : PilFailure::Io, errno_text("PIL: reading from QEMU"));
        }
        reader_.feed(buf, static_cast<std::size_t>(n));
    }
}

pil::Frame PilLink::request(std::uint8_t type, const std::vector<std::uint8_t>& payload, std::size_t reply_len,
                            int timeout_ms) {
    const std::uint16_t seq = seq_;
    seq_ = static_cast<std::uint16_t>(seq_ + 1u);
    const std::string what = pil::message_name(type) + " #" + std::to_string(seq);
    send(pil::encode_frame(type, seq, payload), timeout_ms);
    const pil::Frame f = receive(timeout_ms, "reply to " + what);
    if (f.type == PIL_MSG_FAULT) {
        std::string text;
        try {
            text = pil::describe(pil::decode_fault(f.payload));
        } catch (const PilError& e) {
            text = e.what();
        }
        fail(PilFailure::Fault, "PIL: firmware fault during " + what + ": " + text);
    }
    if (f.type == PIL_MSG_ERROR) {
        std::string text;
        try {
            const pil::ErrorReply e = pil::decode_error(f.payload);
            text = pil::error_text(e.code) + " (code " + std::to_string(e.code) + ", expected sequence " +
                   std::to_string(e.expected_seq) + ")";
        } catch (const PilError& e) {
            text = e.what();
        }
        fail(PilFailure::Refused, "PIL: firmware refused " + what + ": " + text);
    }
    if (f.type != (type | PIL_MSG_REPLY)) {
        fail(PilFailure::Framing, "PIL: " + pil::message_name(f.type) + " in answer to " + what);
    }
    if (f.seq != seq) {
        fail(PilFailure::Sequence, "PIL: reply to " + what + " carries sequence number " + std::to_string(f.seq));
    }
    if (f.payload.size() != reply_len) {
        fail(PilFailure::Framing, "PIL: " + pil::message_name(f.type) + " has " + std::to_string(f.payload.size()) +
                                      " payload bytes, expected " + std::to_string(reply_len));
    }
    return f;
}

pil::ConfigReply PilLink::configure(std::uint8_t method, const std::vector<pil::ParamValue>& params) {
    const pil::Frame f =
        request(PIL_MSG_CONFIG, pil::config_payload(method, params), PIL_LEN_CONFIG_REPLY, ep_.reply_timeout_ms);
    const pil::ConfigReply r = pil::decode_config_reply(f.payload);
    if (r.table_count != params.size()) {
        fail(PilFailure::Config, "PIL: the firmware's parameter table of method " + std::to_string(method) + " has " +
                                     std::to_string(r.table_count) + " rows, the host's " +
                                     std::to_string(params.size()));
    }
    if (r.status != 0) {
        fail(PilFailure::Config, "PIL: the firmware's law refused the parameters of method " + std::to_string(method) +
                                     ": status " + std::to_string(r.status) + " at row " + std::to_string(r.bad_index));
    }
    return r;
}

pil::ConfigReply PilLink::supervise(std::uint8_t supervisor, const std::vector<pil::ParamValue>& params) {
    const pil::Frame f = request(PIL_MSG_SUPERVISOR, pil::supervisor_payload(supervisor, params),
                                 PIL_LEN_SUPERVISOR_REPLY, ep_.reply_timeout_ms);
    const pil::ConfigReply r = pil::decode_supervisor_reply(f.payload);
    if (supervisor != PIL_SUPERVISOR_NONE && r.table_count != params.size()) {
        fail(PilFailure::Config, "PIL: the firmware's go-around supervisor table has " + std::to_string(r.table_count) +
                                     " rows, the host's " + std::to_string(params.size()));
    }
    if (r.status != 0) {
        fail(PilFailure::Config, "PIL: the firmware's go-around supervisor refused its parameters: status " +
                                     std::to_string(r.status) + " at row " + std::to_string(r.bad_index));
    }
    return r;
}

pil::StepReply PilLink::step(const pil::StepInput& in) {
    const pil::Frame f = request(PIL_MSG_STEP, pil::step_payload(in), PIL_LEN_STEP_REPLY, ep_.reply_timeout_ms);
    return pil::decode_step_reply(f.payload);
}

std::int16_t PilLink::reset() {
    const pil::Frame f = request(PIL_MSG_RESET, {}, PIL_LEN_RESET_REPLY, ep_.reply_timeout_ms);
    return pil::decode_reset_reply(f.payload);
}

void PilLink::inject(std::uint8_t fault) {
    const pil::Frame f =
        request(PIL_MSG_INJECT, pil::inject_payload(fault), PIL_LEN_INJECT_REPLY, ep_.reply_timeout_ms);
    if (pil::decode_inject_reply(f.payload) != fault) {
        fail(PilFailure::Framing, "PIL: INJECT reply names another fault");
    }
}

pil::Frame PilLink::exchange_raw(const std::vector<std::uint8_t>& bytes) {
    send(bytes, ep_.reply_timeout_ms);
    return receive(ep_.reply_timeout_ms, "reply to raw bytes");
}

}  // namespace sil
