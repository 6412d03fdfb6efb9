// The split run's vehicle computer as the plant process sees it: see sil/run/remote_vehicle.hpp.
#include "sil/run/remote_vehicle.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <dock/guidance_ref_t.hpp>
#include <dock/nav_estimate_t.hpp>
#include <dock/sim_step_t.hpp>
#include <dock/thruster_cmd_t.hpp>

#include "sil/vehicle/guidance_adapter.hpp"

namespace sil {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kStartRepeatMs = 100;  // SIM_START is repeated this often until the vehicle answers

int remaining_ms(Clock::time_point deadline) {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return ms <= 0 ? 0 : (ms > 600000 ? 600000 : static_cast<int>(ms));
}

std::string seconds_text(std::int64_t utime) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", static_cast<double>(utime) * 1e-6);
    return buf;
}

}  // namespace

RemoteVehicle::RemoteVehicle(Bus& bus, LcmLink& link, const dock::sim_start_t& start, int connect_timeout_ms)
    : link_(link), start_(start), connect_timeout_ms_(connect_timeout_ms) {
    if (start_.run_id == 0) throw std::invalid_argument("RemoteVehicle: run_id must be nonzero");
    // In the order the vehicle side publishes them (sil/vehicle/vehicle_side.cpp).
    link_.inbound<dock::nav_estimate_t>(bus, channel::kNavEstimate);
    link_.inbound<dock::guidance_ref_t>(bus, channel::kGuidanceRef);
    link_.inbound<dock::thruster_cmd_t>(bus, channel::kThrusterCmd);
    link_.receive(channel::kVehicleState, &RemoteVehicle::on_state, this);
    if (start_.level == 1) {
        inputs_ = {channel::kPlantTruth};
    } else {
        inputs_ = {channel::kUsblFix, channel::kDvl, channel::kAhrsDepth};
    }
}

void RemoteVehicle::on_state(const dock::vehicle_state_t& m) {
    if (m.run_id == start_.run_id) replies_.push_back(m);
}

std::int64_t RemoteVehicle::inputs_sent() const {
    std::int64_t n = 0;
    for (const char* c : inputs_)
        n += link_.sent(c);
    return n;
}

void RemoteVehicle::lost(const std::string& why) { throw VehicleLost(why); }

void RemoteVehicle::connect() {
    const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(connect_timeout_ms_);
    Clock::time_point next_start = Clock::now();
    for (;;) {
        for (const dock::vehicle_state_t& m : replies_) {
            if (m.kind == dock::vehicle_state_t::KIND_REFUSED || m.kind == dock::vehicle_state_t::KIND_ABORT) {
                throw std::runtime_error("the vehicle on " + link_.url() + " refused the run: " + m.text);
            }
            if (m.kind != dock::vehicle_state_t::KIND_READY) continue;
            if (m.method_id != start_.method_id || m.law_settings != start_.law_settings) {
                throw std::runtime_error("the vehicle on " + link_.url() + " runs method id " +
                                         std::to_string(m.method_id) + " with law settings '" + m.law_settings +
                                         "', the run is " + start_.method + " with '" + start_.law_settings + "'");
            }
            guidance_ = m.guidance;
            replies_.clear();
            return;
        }
        replies_.clear();
        if (Clock::now() >= deadline) {
            throw std::runtime_error("no vehicle answered SIM_START on " + link_.url() + " within " +
                                     std::to_string(connect_timeout_ms_) +
                                     " ms (start dock-vehicle with the same "
                                     "--lcm-url)");
        }
        if (Clock::now() >= next_start) {
            if (!link_.send(channel::kSimStart, start_)) throw std::runtime_error(link_.failure());
            next_start = Clock::now() + std::chrono::milliseconds(kStartRepeatMs);
        }
        if (link_.handle(std::min(remaining_ms(deadline), remaining_ms(next_start))) < 0) {
            throw std::runtime_error(link_.failure());
        }
    }
}

void RemoteVehicle::tick(std::int64_t utime, bool guidance_tick) {
    const Clock::time_point t0 = Clock::now();
    if (link_.broken()) lost("the link broke: " + link_.failure());
    dock::sim_step_t m{};
    m.run_id = start_.run_id;
    m.kind = dock::sim_step_t::KIND_TICK;
    m.tick = tick_;
    m.utime = utime;
    m.guidance_tick = guidance_tick ? 1 : 0;
    m.inputs_sent = inputs_sent();
    m.outcome = -1;
    if (!link_.send(channel::kSimStep, m)) lost("the link broke: " + link_.failure());
    // The first tick may include the vehicle's own start-up (a PIL firmware boots at its first
    // law step): it gets the connect timeout when that is longer.
    const int timeout_ms =
        tick_ == 0 ? std::max(start_.reply_timeout_ms, connect_timeout_ms_) : start_.reply_timeout_ms;
    const Clock::time_point deadline = t0 + std::chrono::milliseconds(timeout_ms);
    for (;;) {
        for (const dock::vehicle_state_t& r : replies_) {
            if (r.kind == dock::vehicle_state_t::KIND_ABORT) lost("the vehicle aborted: " + r.text);
            if (r.tick != tick_) continue;  // a late duplicate of an earlier answer
            if (r.kind == dock::vehicle_state_t::KIND_FAULT || r.kind == dock::vehicle_state_t::KIND_LINK_FAULT) {
                const bool link = r.kind == dock::vehicle_state_t::KIND_LINK_FAULT;
                const std::string why =
                    (link ? "the vehicle's PIL link failed: " : "the vehicle's law failed: ") + r.text;
                replies_.clear();
                ++tick_;
                throw GuidanceFault(why, link);
            }
            if (r.kind != dock::vehicle_state_t::KIND_DONE) continue;
            if (r.outputs_sent != link_.messages_received()) {
                lost("lost the vehicle's messages: by tick " + std::to_string(tick_) + " it sent " +
                     std::to_string(r.outputs_sent) + ", " + std::to_string(link_.messages_received()) + " arrived");
            }
            replies_.clear();
            ++tick_;
            wait_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
            return;
        }
        replies_.clear();
        if (Clock::now() >= deadline) {
            lost("no reply to tick " + std::to_string(tick_) + " (t = " + seconds_text(utime) + " s) within " +
                 std::to_string(timeout_ms) + " ms: the vehicle process stopped or the link is down");
        }
        if (link_.handle(remaining_ms(deadline)) < 0) lost("the link broke: " + link_.failure());
    }
}

void RemoteVehicle::finish(int outcome, const std::string& outcome_name) {
    dock::sim_step_t m{};
    m.run_id = start_.run_id;
    m.kind = dock::sim_step_t::KIND_END;
    m.tick = tick_;
    m.utime = 0;
    m.guidance_tick = 0;
    m.inputs_sent = inputs_sent();
    m.outcome = static_cast<int8_t>(outcome);
    m.outcome_name = outcome_name;
    (void)link_.send(channel::kSimStep, m);
}

}  // namespace sil
