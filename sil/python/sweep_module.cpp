// libdock_sweep: the sweep engine of dock-sweep as a Python extension (nanobind), for the
// distributed driver `dock-tools sweep` (tools/src/libdock_tools/dask_sweep.py and dask_driver.py,
// docs/distributed.md).
// Everything that decides bytes on disk is the C++ code dock-sweep runs: the command line
// (sil::parse_sweep_line), the request and its work list, the manifest, the results directory
// (lock, read-back and repair, the checked writer), and the runs themselves (sil::run_batch over
// sil::run_one, in the calling process, with the GIL released).
//
// Test-only hook: when the environment variable LIBDOCK_SWEEP_TEST_ABORT_RUN holds a run key
// (level:method:current_index:trial), run_batch calls abort() (core dumps off) instead of running
// that run, so the tests can make a run kill its worker process. With LIBDOCK_SWEEP_TEST_ABORT_ONCE
// set to a path as well, only the first process to create that file (O_EXCL) aborts: the run kills
// its worker once and runs when it is retried.
// Test-only build: compiled with LIBDOCK_SWEEP_FAKE_RUN (tests/dask/CMakeLists.txt), the module's
// runs are the sweep tests' fake ones (tests/sil/sweep_fake_run.hpp): a "worker with another
// build" for the driver's check of each host's first result.
#include <nanobind/nanobind.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <tuple>
#include <unistd.h>
#include <vector>

#include "cli_common.hpp"
#include "sil/plant/plant.hpp"
#include "sil/run/outcome.hpp"
#include "sil/run/run.hpp"
#include "sil/run/settings.hpp"
#include "sil/sweep/sweep_engine.hpp"
#include "sweep_cli.hpp"
#ifdef LIBDOCK_SWEEP_FAKE_RUN
#include "sweep_fake_run.hpp"
#endif

namespace nb = nanobind;
using namespace nb::literals;

namespace {

const char* const kAbortVariable = "LIBDOCK_SWEEP_TEST_ABORT_RUN";
const char* const kAbortOnceVariable = "LIBDOCK_SWEEP_TEST_ABORT_ONCE";

// The abort hook's run: abort now? (once: only the process that creates the marker file)
bool abort_now() {
    const char* once = std::getenv(kAbortOnceVariable);
    if (once == nullptr || *once == '\0') return true;
    const int fd = ::open(once, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) return false;
    ::close(fd);
    return true;
}

using Key = std::tuple<int, int, int, int>;  // (level, method id, current index, trial)

Key key_tuple(const sil::RunKey& k) { return {k.level, k.method_id, k.current_index, k.trial}; }

// A work list shared by the Python objects that need it alive (a Directory keeps a reference).
struct WorkListHandle {
    std::shared_ptr<const sil::WorkList> work;
    const sil::WorkList& get() const { return *work; }
};

struct LineHandle {
    sil::SweepLine line;
};

// A results directory opened for a work list; the lock is held until close() or destruction.
struct DirectoryHandle {
    std::shared_ptr<const sil::WorkList> work;
    std::unique_ptr<sil::SweepDirectory> dir;
    std::vector<std::string> messages;

    sil::SweepDirectory& get() {
        if (!dir) throw std::runtime_error("the results directory was closed");
        return *dir;
    }
};

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty()) out.push_back(line);
    }
    return out;
}

// The test-only abort hook's run, if the variable is set (a malformed key is a usage error).
std::optional<sil::RunKey> abort_key() {
    const char* v = std::getenv(kAbortVariable);
    if (v == nullptr || *v == '\0') return std::nullopt;
    try {
        return sil::parse_run_key(v);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(kAbortVariable) + ": " + e.what());
    }
}

[[noreturn]] void abort_without_core() {
    struct rlimit none {};
    (void)setrlimit(RLIMIT_CORE, &none);
    std::abort();
}

// sil::run_one as the engine's run function, with ODE's per-thread set-up, dock-sweep's
// --throttle-ms and the identity of the run in any error.
sil::RunFunction make_run(long long throttle_ms, std::optional<sil::RunKey> crash) {
    return [throttle_ms, crash](const sil::RunSpec& spec) {
        const sil::RunKey key{spec.level, spec.method_id, spec.current_index, spec.trial};
        if (crash && *crash == key && abort_now()) abort_without_core();
        if (throttle_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(throttle_ms));
        try {
#ifdef LIBDOCK_SWEEP_FAKE_RUN
            return sweep_test::fake_run(spec);
#else
            sil::ode_thread_init();
            return sil::run_one(spec);
#endif
        } catch (const std::exception& e) {
            throw std::runtime_error("run " + sil::to_string(key) + ": " + e.what());
        }
    };
}

std::vector<nb::bytes> run_batch(const WorkListHandle& w, const std::vector<std::size_t>& positions,
                                 long long throttle_ms) {
    for (std::size_t n : positions) {
        if (n >= w.get().size())
            throw std::out_of_range("work-list position " + std::to_string(n) + " is not below " +
                                    std::to_string(w.get().size()));
    }
    const std::optional<sil::RunKey> crash = abort_key();
    std::vector<std::vector<unsigned char>> encoded;
    {
        nb::gil_scoped_release release;
        encoded = sil::run_batch(w.get(), positions, make_run(throttle_ms, crash));
    }
    std::vector<nb::bytes> out;
    out.reserve(encoded.size());
    for (const auto& e : encoded)
        out.emplace_back(reinterpret_cast<const char*>(e.data()), e.size());
    return out;
}

// Decodes one encoded dock.run_result_t (the whole buffer, nothing left over).
dock::run_result_t decode_result(const nb::bytes& b, std::size_t i) {
    dock::run_result_t r;
    const int n = static_cast<int>(b.size());
    if (r.decode(b.c_str(), 0, n) != n)
        throw std::invalid_argument("result " + std::to_string(i) + ": not one encoded dock.run_result_t");
    return r;
}

// Checks a batch of results against the positions they were asked for, then appends them
// (SweepDirectory::append: the read-back checks, the writer, fsync). Returns the outcome codes.
std::vector<int> append(DirectoryHandle& d, const std::vector<nb::bytes>& results,
                        const std::vector<std::size_t>& positions) {
    sil::SweepDirectory& dir = d.get();
    if (results.size() != positions.size()) {
        throw std::invalid_argument("result not appended: " + std::to_string(results.size()) + " results for " +
                                    std::to_string(positions.size()) + " positions");
    }
    std::vector<dock::run_result_t> batch;
    std::vector<int> outcomes;
    for (std::size_t i = 0; i < results.size(); ++i) {
        dock::run_result_t r = decode_result(results[i], i);
        std::size_t at = 0;
        std::string problem = sil::check_result_fields(r);
        if (problem.empty()) problem = sil::check_result_against(r, *d.work, &at);
        if (problem.empty() && at != positions[i]) {
            problem = "run " + sil::to_string(sil::key_of(r)) + " where run " +
                      sil::to_string(d.work->at(positions[i]).key) + " was asked for";
        }
        if (problem.empty() && dir.done(at))
            problem = "run " + sil::to_string(sil::key_of(r)) + " is already in the results log";
        if (!problem.empty()) throw std::invalid_argument("result not appended: " + problem);
        outcomes.push_back(r.outcome);
        batch.push_back(std::move(r));
    }
    {
        nb::gil_scoped_release release;
        dir.append(batch);
    }
    return outcomes;
}

std::unique_ptr<DirectoryHandle> open_directory(const std::string& out_dir, const WorkListHandle& w, bool force_new) {
    auto d = std::make_unique<DirectoryHandle>();
    d->work = w.work;
    std::ostringstream log;
    {
        nb::gil_scoped_release release;
        d->dir = std::make_unique<sil::SweepDirectory>(out_dir, *d->work, force_new, &log);
    }
    d->messages = lines_of(log.str());
    return d;
}

}  // namespace

NB_MODULE(libdock_sweep, m) {
    m.doc() = "dock-sweep's engine for Python: the command line, request, work list, manifest, results directory "
              "and the runs (sil::run_one), byte-compatible with dock-sweep (docs/distributed.md).";

    // Registered after nanobind's own translators, so tried first: the subclasses win.
    nb::exception<sil::cli::UsageError>(m, "UsageError", PyExc_ValueError);
    nb::exception<sil::ManifestMismatch>(m, "DirectoryRefused", PyExc_RuntimeError);

    m.attr("ABORT_RUN_VARIABLE") = kAbortVariable;
    m.attr("ABORT_ONCE_VARIABLE") = kAbortOnceVariable;
    m.attr("MANIFEST_VERSION") = sil::kManifestVersion;

    nb::class_<sil::SweepRequest>(m, "Request", "A sweep request (sil::SweepRequest).")
        .def_static("from_manifest", &sil::parse_manifest, "text"_a,
                    "The request of a manifest.json text (sil::parse_manifest: every check dock-sweep makes).")
        .def("manifest_json", &sil::manifest_json, "manifest.json text of the request, as dock-sweep writes it.")
        .def("differences", &sil::request_differences, "other"_a,
             "Differences from another request, as dock-sweep lists them; empty when they are the same sweep.")
        .def_prop_ro("run_count", &sil::SweepRequest::run_count)
        .def_ro("levels", &sil::SweepRequest::levels)
        .def_ro("method_ids", &sil::SweepRequest::method_ids)
        .def_ro("currents_u_mps", &sil::SweepRequest::currents_u_mps)
        .def_ro("currents_v_mps", &sil::SweepRequest::currents_v_mps)
        .def_ro("trials", &sil::SweepRequest::trials);

    nb::class_<LineHandle>(m, "SweepLine", "A dock-sweep command line, parsed and checked (sil::SweepLine).")
        .def_prop_ro("request", [](const LineHandle& l) { return l.line.request; })
        .def_prop_ro("out_dir", [](const LineHandle& l) { return l.line.out_dir; })
        .def_prop_ro("jobs", [](const LineHandle& l) { return l.line.jobs; })
        .def_prop_ro("force_new", [](const LineHandle& l) { return l.line.force_new; })
        .def_prop_ro("log_failures", [](const LineHandle& l) { return l.line.log_failures; })
        .def_prop_ro("log_runs",
                     [](const LineHandle& l) {
                         std::vector<std::string> out;
                         for (const sil::RunKey& k : l.line.log_runs)
                             out.push_back(sil::to_string(k));
                         return out;
                     })
        .def_prop_ro("quiet", [](const LineHandle& l) { return l.line.quiet; })
        .def_prop_ro("throttle_ms", [](const LineHandle& l) { return l.line.throttle_ms; });

    m.def(
        "parse_sweep_line",
        [](const std::vector<std::string>& args) { return LineHandle{sil::parse_sweep_line(args)}; }, "args"_a,
        "Parses dock-sweep's command line (without the program name) with dock-sweep's code; raises UsageError with "
        "the message dock-sweep prints.");
    m.def("sweep_help", &sil::sweep_help, "dock-sweep's --help text.");
    m.def(
        "setting_table_names",
        [] {
            std::vector<std::string> out;
            for (const sil::SettingTable& t : sil::setting_catalog().tables())
                out.push_back(t.name);
            return out;
        },
        "The names of every --set table: the methods, then usbl, dvl, ahrs, depth, navigation, station.");
    m.def(
        "setting_table",
        [](const std::string& name) {
            nb::list out;
            for (const sil::SettingRow& r : sil::setting_catalog().table(name).rows) {
                nb::dict d;
                d["name"] = r.name;
                d["unit"] = r.unit;
                d["choices"] = r.choices;
                d["min"] = r.min_value;
                d["max"] = r.max_value;
                d["default"] = r.default_value;
                d["settable"] = r.fixed.empty();
                d["source"] = r.source;
                out.append(d);
            }
            return out;
        },
        "name"_a, "The rows of one --set table (dicts: name, unit, choices, min, max, default, settable, source).");

    nb::class_<WorkListHandle>(m, "WorkList", "The work list of a request in execution order (sil::WorkList).")
        .def(
            "__init__",
            [](WorkListHandle* self, const sil::SweepRequest& r) {
                new (self) WorkListHandle{std::make_shared<const sil::WorkList>(r)};
            },
            "request"_a)
        .def("__len__", [](const WorkListHandle& w) { return w.get().size(); })
        .def_prop_ro("request", [](const WorkListHandle& w) { return w.get().request(); })
        .def(
            "key",
            [](const WorkListHandle& w, std::size_t n) {
                if (n >= w.get().size()) throw nb::index_error("work-list position out of range");
                return key_tuple(w.get().at(n).key);
            },
            "n"_a, "(level, method_id, current_index, trial) of position n.")
        .def(
            "key_text",
            [](const WorkListHandle& w, std::size_t n) {
                if (n >= w.get().size()) throw nb::index_error("work-list position out of range");
                return sil::to_string(w.get().at(n).key);
            },
            "n"_a, "level:method:current_index:trial of position n.")
        .def(
            "position_of",
            [](const WorkListHandle& w, const std::string& key) -> std::optional<std::size_t> {
                std::size_t n = 0;
                if (!w.get().position_of(sil::parse_run_key(key), &n)) return std::nullopt;
                return n;
            },
            "key"_a, "The position of a run key (level:method:current_index:trial), or None.");

    nb::class_<DirectoryHandle>(m, "Directory",
                                "A results directory opened for a work list (sil::SweepDirectory): locked, manifest "
                                "written or verified, results log read back and repaired.")
        .def(
            "__init__",
            [](DirectoryHandle* self, const std::string& out_dir, const WorkListHandle& w, bool force_new) {
                std::unique_ptr<DirectoryHandle> d = open_directory(out_dir, w, force_new);
                new (self) DirectoryHandle{std::move(d->work), std::move(d->dir), std::move(d->messages)};
            },
            "out_dir"_a, "work"_a, "force_new"_a = false)
        .def_ro("messages", &DirectoryHandle::messages, "What opening the directory found and did, one line each.")
        .def_prop_ro("resumed", [](DirectoryHandle& d) { return d.get().state().resumed; })
        .def_prop_ro("duplicates", [](DirectoryHandle& d) { return d.get().state().duplicates; })
        .def_prop_ro("cut_bytes", [](DirectoryHandle& d) { return d.get().state().cut_bytes; })
        .def_prop_ro("set_aside", [](DirectoryHandle& d) { return d.get().state().set_aside; })
        .def_prop_ro(
            "outcomes", [](DirectoryHandle& d) { return d.get().state().outcomes; },
            "outcome code -> count over the resumed runs")
        .def_prop_ro(
            "damaged",
            [](DirectoryHandle& d) {
                std::vector<std::tuple<std::int64_t, std::int64_t, std::string>> out;
                for (const sil::DamagedRange& r : d.get().state().damaged)
                    out.emplace_back(r.offset, r.bytes, r.reason);
                return out;
            },
            "(offset, bytes, reason) of each damaged range found")
        .def_prop_ro("results_path", [](DirectoryHandle& d) { return d.get().results_path(); })
        .def(
            "done", [](DirectoryHandle& d, std::size_t n) { return n < d.work->size() && d.get().done(n); }, "n"_a)
        .def(
            "missing",
            [](DirectoryHandle& d, std::optional<std::size_t> limit) {
                return d.get().missing(limit ? *limit : static_cast<std::size_t>(-1));
            },
            "limit"_a = nb::none(), "The work-list positions without a result, in work-list order.")
        .def("append", &append, "results"_a, "positions"_a,
             "Appends encoded results of the given positions (checked, written, fsynced); returns their outcome "
             "codes. Nothing is written when one fails a check (ValueError).")
        .def(
            "close", [](DirectoryHandle& d) { d.dir.reset(); }, "Releases the directory's lock.")
        .def(
            "__enter__", [](DirectoryHandle& d) -> DirectoryHandle& { return d; }, nb::rv_policy::reference)
        .def("__exit__", [](DirectoryHandle& d, nb::args) { d.dir.reset(); });

    m.def("run_batch", &run_batch, "work"_a, "positions"_a, "throttle_ms"_a = 0,
          "Runs the given work-list positions one after the other in this process (sil::run_one, GIL released) and "
          "returns each result as encoded dock.run_result_t bytes. Raises RuntimeError naming the run on a run "
          "error.");
    m.def("outcome_name", &sil::outcome_code_name, "code"_a, "The name of an outcome code (docked, missed, ...).");
}
