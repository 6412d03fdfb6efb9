// Check suite of the results directory (sil/sweep/sweep_dir.cpp and its use by the engine):
// foreign logs, a run log, links in place of the files, the lock.
// Runs use the deterministic fake of sweep_fake_run.hpp; shared fixtures: sweep_fixtures.hpp.

#include <atomic>

#include "sil/sweep/sweep_dir.hpp"

#include "sweep_fixtures.hpp"  // last: it includes check.h

using namespace sweep_test;

START_TEST(test_foreign_run_in_log) {
    // Defect 1: a results log that is not one of this sweep's (its first event another sweep's
    // run, or on another channel, or the file a link) is refused with nothing touched
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    SweepRequest r = small_request();
    sil::run_sweep(r, quiet_options(dir), fake_run);
    SweepRequest elsewhere = r;
    elsewhere.start_x_m = -50.0;
    sil::run_sweep(elsewhere, quiet_options(tmp.sub("other")), fake_run);
    const std::string foreign = read_file(tmp.sub("other") + "/results.lcmlog");
    write_file(dir + "/results.lcmlog", foreign);
    std::string msg = mismatch(r, quiet_options(dir));
    ck_assert_msg(msg.find("not at the manifest's start at byte 0") != std::string::npos, "message: %s", msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == foreign);

    // a run log of one run (first event on PLANT_TRUTH), as a file and through a link
    const std::string run_log = tmp.sub("run.lcmlog");
    {
        lcm_eventlog_t* l = lcm_eventlog_create(run_log.c_str(), "w");
        std::string channel = "PLANT_TRUTH", data(120, 'x');
        lcm_eventlog_event_t ev{};
        ev.channellen = static_cast<int32_t>(channel.size());
        ev.datalen = static_cast<int32_t>(data.size());
        ev.channel = channel.data();
        ev.data = data.data();
        lcm_eventlog_write_event(l, &ev);
        lcm_eventlog_destroy(l);
    }
    const std::string run_bytes = read_file(run_log);
    fs::copy_file(run_log, dir + "/results.lcmlog", fs::copy_options::overwrite_existing);
    msg = mismatch(r, quiet_options(dir));
    ck_assert_msg(msg.find("event on channel 'PLANT_TRUTH', not RUN_RESULT at byte 0") != std::string::npos, "%s",
                  msg.c_str());
    ck_assert(read_file(dir + "/results.lcmlog") == run_bytes);
    fs::remove(dir + "/results.lcmlog");
    fs::create_symlink(run_log, dir + "/results.lcmlog");
    msg = mismatch(r, quiet_options(dir));
    ck_assert_msg(msg.find("is a symbolic link") != std::string::npos, "%s", msg.c_str());
    ck_assert(read_file(run_log) == run_bytes);
    ck_assert(fs::is_symlink(dir + "/results.lcmlog"));
    // --force-new does not follow or move the link either
    sil::SweepOptions o = quiet_options(dir);
    o.force_new = true;
    bool refused = false;
    try {
        sil::run_sweep(r, o, fake_run);
    } catch (const sil::ManifestMismatch&) {
        refused = true;
    }
    ck_assert(refused && fs::is_symlink(dir + "/results.lcmlog") && read_file(run_log) == run_bytes);
    // a link as manifest.json is refused the same way
    fs::remove(dir + "/results.lcmlog");
    fs::rename(dir + "/manifest.json", tmp.sub("m.json"));
    fs::create_symlink(tmp.sub("m.json"), dir + "/manifest.json");
    refused = false;
    try {
        sil::run_sweep(r, quiet_options(dir), fake_run);
    } catch (const sil::ManifestMismatch& e) {
        refused = std::string(e.what()).find("symbolic link") != std::string::npos;
    }
    ck_assert(refused);
}
END_TEST

START_TEST(test_directory_lock) {
    // a second sweep on a directory that one is working in is refused
    TmpDir tmp;
    const std::string dir = tmp.sub("s");
    SweepRequest r = small_request();
    std::atomic<int> refused{0};
    std::atomic<bool> tried{false};
    auto nested = [&](const sil::RunSpec& s) {
        if (!tried.exchange(true)) {
            try {
                sil::run_sweep(r, quiet_options(dir), fake_run);
            } catch (const std::runtime_error& e) {
                if (std::string(e.what()).find("another dock-sweep") != std::string::npos) ++refused;
            }
        }
        return fake_run(s);
    };
    sil::SweepSummary s = sil::run_sweep(r, quiet_options(dir, 1), nested);
    ck_assert_int_eq(refused.load(), 1);
    ck_assert_int_eq(s.remaining, 0);
}
END_TEST

int main() {
    return run_suite("sweep_dir", {
                                      {"foreign_run_in_log", test_foreign_run_in_log},
                                      {"directory_lock", test_directory_lock},
                                  });
}
