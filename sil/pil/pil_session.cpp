// One law's processor-in-the-loop session: see sil/pil/pil_session.hpp.
#include "sil/pil/pil_session.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <utility>

#include "sil/pil/pil_link.hpp"

namespace sil {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PilSession::PilSession(const PilEndpoint& endpoint, std::uint8_t method, std::vector<pil::ParamValue> rows,
                       std::uint8_t supervisor, std::vector<pil::ParamValue> supervisor_rows)
    : ep_(endpoint), method_(method), rows_(std::move(rows)), supervisor_(supervisor),
      supervisor_rows_(std::move(supervisor_rows)) {
    check_pil_endpoint(ep_);  // before the run: a missing image or QEMU is a usage error
}

PilSession::~PilSession() = default;

void PilSession::failed(const PilError& e) {
    link_.reset();  // the link has killed QEMU already
    if (ep_.report) {
        std::lock_guard<std::mutex> lock(ep_.report->mutex);
        ep_.report->fault = e.what();
    }
    throw e;
}

// QEMU, HELLO, then CONFIG with every row of the law's descriptor table, then the supervisor's
// rows when there is one.
void PilSession::start() {
    const auto t0 = std::chrono::steady_clock::now();
    link_.reset(new PilLink(ep_));
    (void)link_->configure(method_, rows_);
    if (supervisor_ != PIL_SUPERVISOR_NONE) {
        (void)link_->supervise(supervisor_, supervisor_rows_);
    }
    if (ep_.report) {
        std::lock_guard<std::mutex> lock(ep_.report->mutex);
        ep_.report->startup_s += seconds_since(t0);
        ep_.report->instructions_per_count = link_->instructions_per_count();
        ep_.report->stack_bytes = link_->hello().stack_bytes;
    }
}

pil::StepReply PilSession::step(const pil::StepInput& in) {
    pil::StepReply r;
    try {
        if (!link_) {
            start();
        }
        if (ep_.inject_fault != 0 && steps_ == ep_.inject_after_steps) {
            link_->inject(ep_.inject_fault);
        }
        const auto t0 = std::chrono::steady_clock::now();
        r = link_->step(in);
        const double dt = seconds_since(t0);
        ++steps_;
        if (ep_.report) {
            PilReport& rep = *ep_.report;
            std::lock_guard<std::mutex> lock(rep.mutex);
            rep.counts_min = (rep.steps == 0 || r.counter < rep.counts_min) ? r.counter : rep.counts_min;
            rep.counts_max = std::max(rep.counts_max, r.counter);
            rep.counts_sum += r.counter;
            rep.steps += 1;
            rep.stack_step_max = std::max(rep.stack_step_max, r.stack_step_bytes);
            rep.stack_max_used = std::max(rep.stack_max_used, r.stack_max_used);
            rep.link_s += dt;
        }
    } catch (const PilError& e) {
        failed(e);
    }
    return r;
}

std::int16_t PilSession::reset() {
    std::int16_t st = 0;
    if (link_) {
        try {
            st = link_->reset();
        } catch (const PilError& e) {
            failed(e);
        }
    }
    return st;
}

}  // namespace sil
