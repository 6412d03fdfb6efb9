// The event logs of finished runs: see sil/sweep/sweep_logs.hpp.
#include "sil/sweep/sweep_logs.hpp"

#include <algorithm>
#include <csignal>
#include <mutex>
#include <pthread.h>
#include <thread>

#include "sil/sweep/sweep_dir.hpp"

namespace sil {

LogsOfFinished write_logs_of_finished(const WorkList& work, const std::vector<std::size_t>& positions,
                                      const std::function<dock::run_result_t(const RunSpec&)>& run,
                                      const RerunForLogs& how) {
    LogsOfFinished out;
    std::mutex mu;
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
        sigset_t block;  // signals go to the main thread (the program's stop handler), never into a run
        sigemptyset(&block);
        sigaddset(&block, SIGINT);
        sigaddset(&block, SIGTERM);
        pthread_sigmask(SIG_BLOCK, &block, nullptr);
        if (how.thread_init) how.thread_init();
        while (how.stop == nullptr || !how.stop->load()) {
            const std::size_t i = next.fetch_add(1);
            if (i >= positions.size()) break;
            const std::size_t n = positions[i];
            const WorkItem w = work.at(n);
            try {
                RunSpec spec = make_run_spec(work.request(), w);
                spec.log_path = how.log_path(w.key);
                if (check_plain_file(spec.log_path) == PathKind::Regular)
                    (void)move_to_fresh_name(spec.log_path, "old");
                const dock::run_result_t r = run(spec);
                std::lock_guard<std::mutex> g(mu);
                ++out.logged;
                out.differed += r.outcome != how.stored_outcome(n) ? 1 : 0;
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> g(mu);
                if (out.error.empty()) out.error = "run " + to_string(w.key) + " (its event log): " + e.what();
                next.store(positions.size());
            }
        }
        if (how.thread_cleanup) how.thread_cleanup();
    };
    std::vector<std::thread> threads;
    const unsigned jobs = std::max(1u, std::min<unsigned>(how.jobs, static_cast<unsigned>(positions.size())));
    for (unsigned j = 0; j < jobs; ++j)
        threads.emplace_back(worker);
    for (std::thread& t : threads)
        t.join();
    return out;
}

}  // namespace sil
