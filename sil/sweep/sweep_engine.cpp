// The sweep engine: see sil/sweep/sweep_engine.hpp.
#include "sil/sweep/sweep_engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <pthread.h>
#include <set>
#include <thread>

#include "sil/base/safe_write.hpp"
#include "sil/base/text.hpp"
#include "sil/run/outcome.hpp"
#include "sil/sweep/manifest_schema.hpp"
#include "sil/sweep/sweep_logs.hpp"
#include "sil/vehicle/methods.hpp"

namespace fs = std::filesystem;

namespace sil {

namespace {

const char* const kManifestFile = "manifest.json";
const char* const kResultsFile = "results.lcmlog";

// Checks or writes the manifest; throws ManifestMismatch for another sweep's directory.
void settle_manifest(const std::string& dir, const SweepRequest& request, const std::string& manifest_path,
                     const std::string& results_path) {
    if (check_plain_file(manifest_path) == PathKind::Regular) {
        SweepRequest existing;
        try {
            existing = parse_manifest(read_small_file(manifest_path, manifest_max_bytes()));
        } catch (const std::exception& e) {
            throw ManifestMismatch(manifest_path + ": cannot be used as this sweep's manifest (" + e.what() +
                                   "); nothing was changed; use another --out directory or --force-new");
        }
        const std::vector<std::string> diff = request_differences(existing, request);
        if (!diff.empty()) {
            std::string msg = dir + " holds a different sweep:";
            for (const std::string& d : diff)
                msg += "\n  " + d;
            msg +=
                "\nuse another --out directory, repeat the original request to resume it, or --force-new to start over";
            throw ManifestMismatch(msg);
        }
        return;
    }
    if (check_plain_file(results_path) == PathKind::Regular) {
        throw ManifestMismatch(results_path + " exists without " + std::string(kManifestFile) +
                               ": unknown request; nothing was changed; use another --out directory or --force-new");
    }
    create_file_atomically(manifest_path, manifest_json(request));
}

}  // namespace

std::string run_log_path(const std::string& out_dir, const RunKey& key) {
    std::string method;
    try {
        method = method_name(key.method_id);
    } catch (const std::invalid_argument&) {
        method = "method" + std::to_string(key.method_id);
    }
    return (fs::path(out_dir) / "runs" /
            ("L" + std::to_string(key.level) + "_" + method + "_c" + std::to_string(key.current_index) + "_t" +
             std::to_string(key.trial) + ".lcmlog"))
        .string();
}

// ---- the directory --------------------------------------------------------------------------
// The constructor settles the files (lock, links, --force-new, manifest); read_back reads the
// results log under the contract and repairs it without losing a byte.

SweepDirectory::SweepDirectory(const std::string& out_dir, const WorkList& work, bool force_new, std::ostream* out)
    : dir_(out_dir), work_(work), done_(work.size(), 0) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);  // its parents are followed: the user named them
    std::string last = out_dir;
    while (last.size() > 1 && last.back() == '/')
        last.pop_back();  // "DIR/" would resolve a link at DIR
    if (fs::is_symlink(last, ec)) {
        throw ManifestMismatch(out_dir + " is a symbolic link; dock-sweep does not follow a link to its results "
                                         "directory (nothing was changed; give --out the directory it points to)");
    }
    if (ec || !fs::is_directory(out_dir))
        throw std::runtime_error(out_dir + ": cannot create directory: " + ec.message());
    lock_.reset(new DirLock(last));
    const std::string manifest_path = (fs::path(out_dir) / kManifestFile).string();
    const std::string results = results_path();
    // Refuse links before anything moves.
    check_plain_file(manifest_path);
    check_plain_file(results);
    if (force_new) {
        for (const std::string& p : {manifest_path, results}) {
            if (check_plain_file(p) == PathKind::Regular) {
                const std::string to = move_to_fresh_name(p, "old");
                state_.set_aside.push_back(to);
                if (out) *out << "dock-sweep: moved " << p << " to " << to << " (--force-new)\n";
            }
        }
    }
    settle_manifest(out_dir, work.request(), manifest_path, results);
    read_back(out);
    writer_.reset(new ResultsWriter(open_for_append(results), results, state_.resumed + state_.duplicates));
}

void SweepDirectory::read_back(std::ostream* out) {
    const std::string results = results_path();
    const WorkList& work = work_;
    std::vector<std::pair<std::int64_t, std::int64_t>> kept;  // (offset, bytes) of each valid event
    std::unique_ptr<MappedFile> mapped;
    if (check_plain_file(results) == PathKind::Regular) mapped.reset(new MappedFile(results));
    const unsigned char* bytes = mapped ? mapped->data() : nullptr;
    const ResultsLogScan scan =
        scan_results(bytes, mapped ? mapped->size() : 0, kResultsFile, &work,
                     [&](const dock::run_result_t& r, std::size_t n, std::int64_t offset, std::int64_t len) {
                         kept.emplace_back(offset, len);
                         if (r.outcome == static_cast<int8_t>(Outcome::LinkFault)) {
                             ++state_.link_faults;  // not the law's result: the run is done again
                             return;
                         }
                         if (done_[n]) {
                             ++state_.duplicates;
                             return;
                         }
                         done_[n] = static_cast<unsigned char>(1 + r.outcome);  // done when the directory opened
                         ++state_.resumed;
                         ++state_.outcomes[r.outcome];
                     });
    state_.damaged = scan.damaged;
    if (scan.file_bytes > 0 && !scan.first_event_valid && !scan.torn_only) {
        throw ManifestMismatch(results + ": its first event is not a valid result of this sweep (" +
                               scan.first_event_problem +
                               " at byte 0); nothing was changed; use another --out "
                               "directory, or move the file away");
    }
    for (const DamagedRange& d : scan.damaged) {
        if (out)
            *out << "dock-sweep: " << kResultsFile << ": " << d.reason << " at byte " << d.offset << " (" << d.bytes
                 << " bytes)\n";
    }
    const std::int64_t events = scan.valid_events;
    if (scan.middle_damaged()) {
        // Damage before the tail: the whole file goes aside, the valid events are written anew.
        const std::string aside = copy_range_to_fresh_name(results, 0, scan.file_bytes, "damaged");
        state_.set_aside.push_back(aside);
        std::string fresh;
        std::int64_t number = 0;
        for (const auto& [offset, len] : kept) {
            dock::run_result_t r;
            const unsigned char* ev = bytes + offset;
            const auto chan = static_cast<std::size_t>(ev[20]) << 24 | static_cast<std::size_t>(ev[21]) << 16 |
                              static_cast<std::size_t>(ev[22]) << 8 | ev[23];
            const int data_len = static_cast<int>(static_cast<std::size_t>(len) - results_log::kHeaderBytes - chan);
            r.decode(ev + results_log::kHeaderBytes + chan, 0, data_len);  // decoded once already by the scan
            const std::vector<unsigned char> enc = encode_result_event(r, number++);
            fresh.append(reinterpret_cast<const char*>(enc.data()), enc.size());
        }
        mapped.reset();
        replace_file(results, fresh);
        state_.cut_bytes = scan.file_bytes - static_cast<std::int64_t>(fresh.size());
        if (out) {
            *out << "dock-sweep: copied " << results << " to " << aside << ", then rewrote it with its " << events
                 << " valid events (" << state_.cut_bytes << " bytes of damage left out)\n";
        }
    } else if (scan.tail_damaged()) {
        const DamagedRange& tail = scan.damaged.back();
        const std::string aside = copy_range_to_fresh_name(results, tail.offset, tail.bytes, "damaged");
        state_.set_aside.push_back(aside);
        mapped.reset();  // no page of the map may lie beyond the new end
        truncate_file(results, tail.offset);
        state_.cut_bytes = tail.bytes;
        if (out) {
            *out << "dock-sweep: kept " << events << " events; copied the " << tail.bytes << " damaged bytes to "
                 << aside << " and cut the file to " << tail.offset << " bytes\n";
        }
    }
    if (state_.duplicates > 0 && out)
        *out << "dock-sweep: " << state_.duplicates << " duplicate events in " << results << " ignored\n";
    if (state_.link_faults > 0 && out)
        *out << "dock-sweep: " << state_.link_faults << " runs in " << results
             << " ended by a PIL link fault (not the law's doing): run again\n";
}

SweepDirectory::~SweepDirectory() = default;

std::string SweepDirectory::results_path() const { return (fs::path(dir_) / kResultsFile).string(); }

std::string SweepDirectory::run_log_path(const RunKey& key) const { return sil::run_log_path(dir_, key); }

std::vector<std::size_t> SweepDirectory::missing(std::size_t limit) const {
    std::vector<std::size_t> out;
    for (std::size_t n = 0; n < done_.size() && out.size() < limit; ++n) {
        if (!done_[n]) out.push_back(n);
    }
    return out;
}

void SweepDirectory::append(const std::vector<dock::run_result_t>& results) {
    std::vector<std::size_t> positions;
    for (const dock::run_result_t& r : results) {
        std::size_t n = 0;
        std::string problem = check_result_fields(r);
        if (problem.empty()) problem = check_result_against(r, work_, &n);
        if (!problem.empty()) throw std::invalid_argument("result not appended: " + problem);
        positions.push_back(n);
    }
    lock_->check_held();
    for (const dock::run_result_t& r : results)
        writer_->write(r);
    writer_->sync();
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (results[i].outcome != static_cast<int8_t>(Outcome::LinkFault)) done_[positions[i]] = kDoneNow;
    }
}

std::vector<std::vector<unsigned char>> run_batch(const WorkList& work, const std::vector<std::size_t>& positions,
                                                  const RunFunction& run) {
    std::vector<std::vector<unsigned char>> out;
    for (std::size_t n : positions) {
        const WorkItem w = work.at(n);
        const dock::run_result_t r = run(make_run_spec(work.request(), w));
        std::size_t at = 0;
        std::string problem = check_result_fields(r);
        if (problem.empty()) problem = check_result_against(r, work, &at);
        if (problem.empty() && at != n) problem = "the run function returned run " + to_string(key_of(r));
        if (!problem.empty()) throw std::runtime_error("run " + to_string(w.key) + ": " + problem);
        std::vector<unsigned char> bytes(static_cast<std::size_t>(r.getEncodedSize()));
        r.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
        out.push_back(std::move(bytes));
    }
    return out;
}

// ---- the pool -------------------------------------------------------------------------------

namespace {

bool same_result(const dock::run_result_t& a, const dock::run_result_t& b) {
    dock::run_result_t x = a, y = b;
    x.wall_time_s = 0.0;
    y.wall_time_s = 0.0;
    const int n = x.getEncodedSize();
    if (n != y.getEncodedSize()) return false;
    std::vector<unsigned char> bx(static_cast<std::size_t>(n)), by(static_cast<std::size_t>(n));
    x.encode(bx.data(), 0, n);
    y.encode(by.data(), 0, n);
    return bx == by;
}

std::string format_duration(double s) {
    if (!std::isfinite(s) || s < 0) return "?";
    const long t = static_cast<long>(std::llround(s));
    char buf[64];
    if (t >= 3600) {
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
    } else if (t >= 60) {
        std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    } else {
        std::snprintf(buf, sizeof buf, "%lds", t);
    }
    return buf;
}

// Prints the progress line: at most 4x/s on a terminal, one line per 10 s otherwise.
class Progress {
  public:
    Progress(const SweepOptions& o, const SweepSummary& s)
        : o_(o), s_(s), t0_(Clock::now()), last_(t0_ - std::chrono::hours(1)) {}
    void tick() {
        const auto now = Clock::now();
        if (now - last_ >= (o_.progress_tty ? std::chrono::milliseconds(250) : std::chrono::milliseconds(10000))) {
            print(false);
            last_ = now;
        }
    }
    void print(bool final_line) {
        if (o_.log == nullptr || !o_.progress_line) return;
        const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
        const std::size_t finished = s_.resumed + s_.executed;
        const double rate = el > 0 ? static_cast<double>(s_.executed) / el : 0.0;
        const double eta = rate > 0 ? static_cast<double>(s_.total - finished) / rate : NAN;
        char buf[200];
        std::snprintf(buf, sizeof buf, "dock-sweep: %zu/%zu runs (%.1f%%), %.2f runs/s, ETA %s", finished, s_.total,
                      s_.total ? 100.0 * static_cast<double>(finished) / static_cast<double>(s_.total) : 100.0, rate,
                      finished == s_.total ? "0s" : format_duration(eta).c_str());
        if (o_.progress_tty) {
            *o_.log << '\r' << buf << "\033[K";
            if (final_line) *o_.log << '\n';
        } else {
            *o_.log << buf << '\n';
        }
        o_.log->flush();
    }

  private:
    using Clock = std::chrono::steady_clock;
    const SweepOptions& o_;
    const SweepSummary& s_;
    Clock::time_point t0_, last_;
};

// Runs work-list position n (and, for --log-failures, repeats a failed run with its event log,
// setting *relog_differs when the repeat differs). Throws what the run throws, or for a result
// that fails the read-back checks or is another run.
using Execute = std::function<dock::run_result_t(std::size_t, bool*)>;

Execute make_execute(const WorkList& work, const SweepDirectory& dir, const SweepOptions& options,
                     const std::set<RunKey>& logged, const RunFunction& run) {
    // A per-run log replaces no file: an earlier one is moved to a fresh name first.
    const auto log_path_for = [&dir](const RunKey& key) {
        const std::string p = dir.run_log_path(key);
        if (check_plain_file(p) == PathKind::Regular) (void)move_to_fresh_name(p, "old");
        return p;
    };
    return [&work, &options, &logged, run, log_path_for](std::size_t n, bool* relog_differs) {
        const WorkItem w = work.at(n);
        RunSpec spec = make_run_spec(work.request(), w);
        if (logged.count(w.key) != 0) spec.log_path = log_path_for(w.key);
        dock::run_result_t r = run(spec);
        std::size_t at = 0;
        std::string problem = check_result_fields(r);
        if (problem.empty()) problem = check_result_against(r, work, &at);
        if (problem.empty() && at != n) problem = "the run function returned run " + to_string(key_of(r));
        if (!problem.empty()) throw std::runtime_error("bad result: " + problem);
        if (options.log_failures && r.outcome != static_cast<int8_t>(Outcome::Docked) && spec.log_path.empty()) {
            spec.log_path = log_path_for(w.key);
            *relog_differs = !same_result(r, run(spec));
        }
        return r;
    };
}

// The one worker pool: `jobs` threads take the next position not yet done from a shared counter
// and queue their results; the calling thread writes them a batch at a time, in completion order
// (SweepDirectory::append: checked, written, fsynced).
class Pool {
  public:
    Pool(const WorkList& work, SweepDirectory& dir, const SweepOptions& options, Execute execute)
        : work_(work), dir_(dir), options_(options), execute_(std::move(execute)) {}

    // Runs every missing position (or until a stop or an error); counts into summary.
    void run(unsigned jobs, SweepSummary* summary, Progress* progress) {
        workers_left_ = jobs;
        std::vector<std::thread> threads;
        for (unsigned j = 0; j < jobs; ++j)
            threads.emplace_back([this] { worker(); });
        std::unique_lock<std::mutex> lk(mu_);
        while (true) {
            cv_.wait_for(lk, std::chrono::milliseconds(250), [&] { return !queue_.empty() || workers_left_ == 0; });
            std::vector<dock::run_result_t> batch;
            batch.swap(queue_);
            const bool finished = workers_left_ == 0;
            lk.unlock();
            write(batch, summary);
            if (!finished) progress->tick();
            lk.lock();
            if (finished && queue_.empty()) break;
        }
        lk.unlock();
        for (std::thread& t : threads)
            t.join();
    }

    std::string run_error;           // the first run-function error
    std::string io_error;            // the first write error
    std::size_t relog_mismatch = 0;  // --log-failures re-runs that differed

  private:
    void write(const std::vector<dock::run_result_t>& batch, SweepSummary* summary) {
        if (!io_error.empty() || batch.empty()) return;
        try {
            dir_.append(batch);
            summary->executed += batch.size();
            for (const dock::run_result_t& r : batch)
                ++summary->outcomes[r.outcome];
        } catch (const std::exception& e) {
            io_error = e.what();
            abort_ = true;
        }
    }

    void record_error(const std::string& what) {
        std::lock_guard<std::mutex> g(mu_);
        if (run_error.empty()) run_error = what;
        abort_ = true;
    }

    bool stop_requested() const { return abort_.load() || (options_.stop != nullptr && options_.stop->load()); }

    // Calls a per-thread hook; false (and the error recorded) when it throws.
    bool hook(const std::function<void()>& f, const char* what) {
        if (!f) return true;
        try {
            f();
            return true;
        } catch (const std::exception& e) {
            record_error(std::string(what) + e.what());
            return false;
        }
    }

    void worker() {
        // SIGINT / SIGTERM go to the main thread (the program's stop handler), never into a run.
        sigset_t block;
        sigemptyset(&block);
        sigaddset(&block, SIGINT);
        sigaddset(&block, SIGTERM);
        pthread_sigmask(SIG_BLOCK, &block, nullptr);
        const bool ready = hook(options_.thread_init, "worker set-up: ");
        while (ready && !stop_requested()) {
            const std::size_t n = next_.fetch_add(1);
            if (n >= work_.size()) break;
            if (dir_.done(n)) continue;
            try {
                bool differs = false;
                dock::run_result_t r = execute_(n, &differs);
                const bool link_fault = r.outcome == static_cast<int8_t>(Outcome::LinkFault);
                {
                    std::lock_guard<std::mutex> g(mu_);
                    relog_mismatch += differs ? 1 : 0;
                    queue_.push_back(std::move(r));
                }
                if (link_fault) {  // written (a record, not done), then the sweep stops: docs/pil.md
                    record_error("run " + to_string(work_.at(n).key) +
                                 ": the PIL link or its emulator failed on every attempt (the lines above name each); "
                                 "written as link_fault, which the next run of the same command runs again");
                }
            } catch (const std::exception& e) {
                record_error("run " + to_string(work_.at(n).key) + ": " + e.what());
            } catch (...) {
                record_error("run " + to_string(work_.at(n).key) + ": unknown exception");
            }
            cv_.notify_one();
        }
        hook(options_.thread_cleanup, "worker clean-up: ");
        {
            std::lock_guard<std::mutex> g(mu_);
            --workers_left_;
        }
        cv_.notify_one();
    }

    const WorkList& work_;
    SweepDirectory& dir_;
    const SweepOptions& options_;
    Execute execute_;
    std::mutex mu_;
    std::condition_variable cv_;
    std::atomic<bool> abort_{false};
    std::atomic<std::size_t> next_{0};
    std::size_t workers_left_ = 0;
    std::vector<dock::run_result_t> queue_;
};

// The positions whose logs write_logs_of_finished writes: the --log-run runs finished before this
// call, and with --log-failures the failed runs finished before it that have no log yet.
std::vector<std::size_t> finished_runs_to_log(const WorkList& work, const SweepDirectory& dir,
                                              const SweepOptions& options, const std::set<RunKey>& logged) {
    std::vector<std::size_t> out;
    for (std::size_t n = 0; n < work.size(); ++n) {
        const int outcome = dir.resumed_outcome(n);
        if (outcome < 0) continue;
        const RunKey key = work.at(n).key;
        if (logged.count(key) != 0 || (options.log_failures && outcome != static_cast<int>(Outcome::Docked) &&
                                       check_plain_file(dir.run_log_path(key)) == PathKind::Missing)) {
            out.push_back(n);
        }
    }
    return out;
}

}  // namespace

SweepSummary run_sweep(const SweepRequest& request, const SweepOptions& options, const RunFunction& run) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    if (!run) throw std::invalid_argument("no run function");
    if (options.out_dir.empty()) throw std::invalid_argument("no results directory (--out DIR)");
    const WorkList work(request);
    const std::set<RunKey> logged(options.log_runs.begin(), options.log_runs.end());
    for (const RunKey& k : logged) {
        std::size_t n = 0;
        if (!work.position_of(k, &n))
            throw std::invalid_argument("--log-run " + to_string(k) + " is not a run of this sweep");
    }
    std::ostream* out = options.log;
    SweepDirectory dir(options.out_dir, work, options.force_new, out);
    SweepSummary summary;
    summary.total = work.size();
    summary.resumed = dir.state().resumed;
    summary.outcomes = dir.state().outcomes;
    summary.truncated_bytes = dir.state().cut_bytes;
    if (!dir.state().damaged.empty()) summary.truncation_problem = dir.state().damaged.front().reason;
    const std::size_t pending = summary.total - summary.resumed;
    if (out && summary.resumed > 0) {
        *out << "dock-sweep: resuming " << options.out_dir << ": " << summary.resumed << " of " << summary.total
             << " runs already finished, " << pending << " to run\n";
    }
    if (!logged.empty() || options.log_failures) {
        // per-run logs: DIR/runs, made here, never reached through a link, and the logs asked for
        // by name checked before any run (sil/base/safe_write.hpp; OutputRefused: exit 3)
        const OutputDir runs((fs::path(options.out_dir) / "runs").string());
        for (const RunKey& k : logged)
            runs.check(fs::path(dir.run_log_path(k)).filename().string());
    }
    const unsigned threads = options.jobs != 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
    // the logs asked for of runs already finished: their results are in the log, only logs are written
    const std::vector<std::size_t> relog = finished_runs_to_log(work, dir, options, logged);
    Pool pool(work, dir, options, make_execute(work, dir, options, logged, run));
    if (pending > 0) {
        const unsigned jobs = static_cast<unsigned>(std::min<std::size_t>(threads, pending));
        Progress progress(options, summary);
        pool.run(jobs, &summary, &progress);
        progress.print(true);
    }
    if (!pool.io_error.empty()) throw std::runtime_error(pool.io_error);
    if (!relog.empty() && pool.run_error.empty() && (options.stop == nullptr || !options.stop->load())) {
        if (out) {
            *out << "dock-sweep: writing the event logs of " << relog.size()
                 << " runs finished before (their results are in the results log already; only the logs are "
                    "written, to "
                 << (fs::path(options.out_dir) / "runs").string() << ")\n";
        }
        RerunForLogs how;
        how.log_path = [&dir](const RunKey& k) { return dir.run_log_path(k); };
        how.stored_outcome = [&dir](std::size_t n) { return dir.resumed_outcome(n); };
        how.thread_init = options.thread_init;
        how.thread_cleanup = options.thread_cleanup;
        how.stop = options.stop;
        how.jobs = threads;
        const LogsOfFinished l = write_logs_of_finished(work, relog, run, how);
        summary.logs_written = l.logged;
        if (!l.error.empty()) pool.run_error = l.error;
        if (l.differed > 0 && out) {
            *out << "dock-sweep: warning: " << l.differed
                 << " runs re-run for their event log ended with another outcome than the one in the results log "
                    "(not deterministic?)\n";
        }
    }
    if (pool.relog_mismatch > 0 && out) {
        *out << "dock-sweep: warning: " << pool.relog_mismatch
             << " failed runs gave a different result when re-run for their event log (not deterministic?)\n";
    }
    summary.remaining = summary.total - summary.resumed - summary.executed;
    summary.error = pool.run_error;
    summary.stopped = options.stop != nullptr && options.stop->load() && summary.remaining > 0;
    summary.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    summary.runs_per_s = summary.wall_time_s > 0 ? static_cast<double>(summary.executed) / summary.wall_time_s : 0.0;
    return summary;
}

}  // namespace sil
