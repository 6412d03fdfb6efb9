// The vehicle computer as a process of its own: see sil/vehicle/vehicle_server.hpp.
#include "sil/vehicle/vehicle_server.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <memory>
#include <stdexcept>

#include <dock/ahrs_depth_t.hpp>
#include <dock/dvl_t.hpp>
#include <dock/plant_truth_t.hpp>
#include <dock/sim_start_t.hpp>
#include <dock/sim_step_t.hpp>
#include <dock/usbl_fix_t.hpp>
#include <dock/vehicle_state_t.hpp>

#include "sil/messaging/bus.hpp"
#include "sil/sensing/sensing_settings.hpp"
#include "sil/vehicle/methods.hpp"
#include "sil/vehicle/vehicle_side.hpp"

namespace sil {

namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return ms <= 0 ? 0 : (ms > 600000 ? 600000 : static_cast<int>(ms));
}

std::string method_text(int id) {
    try {
        return method_name(id) + " (id " + std::to_string(id) + ")";
    } catch (const std::invalid_argument&) {
        return "id " + std::to_string(id);
    }
}

class Server {
  public:
    Server(const std::string& url, const VehicleServerConfig& config) : link_(url), config_(config) {
        link_.receive(channel::kSimStart, &Server::on_start, this);
        link_.receive(channel::kSimStep, &Server::on_step, this);
    }

    VehicleServerResult run() {
        VehicleServerResult r = serve_run();
        r.messages_sent = link_.messages_sent();
        r.messages_received = link_.messages_received();
        return r;
    }

  private:
    VehicleServerResult serve_run() {
        if (!wait_for_start()) return result_;
        const std::string refusal = refusal_of(start_);
        if (!refusal.empty()) return refuse(refusal);
        try {
            build();
        } catch (const std::exception& e) {  // the law, the PIL endpoint or the prior refused
            return refuse(e.what());
        }
        if (!reply(dock::vehicle_state_t::KIND_READY, 0, 0, "")) return failed(link_.failure());
        return serve();
    }

    void on_start(const dock::sim_start_t& m) {
        if (!have_start_) {
            start_ = m;
            have_start_ = true;
        } else if (m.run_id == start_.run_id) {
            repeated_start_ = true;  // our READY has not arrived yet
        }
    }
    void on_step(const dock::sim_step_t& m) {
        if (serving_ && m.run_id == start_.run_id) steps_.push_back(m);
    }

    bool wait_for_start() {
        const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(config_.connect_timeout_ms);
        while (!have_start_) {
            const int r = link_.handle(remaining_ms(deadline));
            if (r < 0) {
                failed(link_.failure());
                return false;
            }
            if (r == 0 && Clock::now() >= deadline) {
                result_.end = VehicleServerEnd::NoPlant;
                result_.text =
                    "no SIM_START on " + link_.url() + " within " + std::to_string(config_.connect_timeout_ms) + " ms";
                return false;
            }
        }
        result_.level = start_.level;
        result_.current_x_mps = start_.current_x_mps;
        result_.current_y_mps = start_.current_y_mps;
        result_.current_index = start_.current_index;
        result_.trial = start_.trial;
        return true;
    }

    // Why this vehicle does not serve the run SIM_START asks for; empty when it does.
    std::string refusal_of(const dock::sim_start_t& s) const {
        if (s.protocol_version != dock::sim_start_t::PROTOCOL_VERSION) {
            return "SIM_START speaks protocol version " + std::to_string(s.protocol_version) + ", this vehicle " +
                   std::to_string(dock::sim_start_t::PROTOCOL_VERSION);
        }
        if (s.run_id == 0) return "SIM_START carries run id 0";
        if (s.method_id != config_.method_id) {
            return "the run asks for method " + method_text(s.method_id) + ", this vehicle runs " +
                   method_text(config_.method_id);
        }
        const std::string& mine = config_.settings_text;
        if (s.law_settings != mine) {
            return "the run asks for law settings '" + s.law_settings + "', this vehicle has '" + mine + "'";
        }
        if (s.level < 1 || s.level > 3) return "the run asks for level " + std::to_string(s.level) + " (1, 2 or 3)";
        if (!(s.control_period_s == config_.control.dt_s)) {
            return "the run's control period is " + std::to_string(s.control_period_s) +
                   " s, this vehicle's controller runs at " + std::to_string(config_.control.dt_s) + " s";
        }
        if (!(std::isfinite(s.realtime_factor) && s.realtime_factor >= 0.0)) return "SIM_START: bad realtime factor";
        if (s.reply_timeout_ms <= 0) return "SIM_START: reply timeout must be > 0 ms";
        return "";
    }

    void build() {
        NavPrior prior;
        prior.x_m = start_.prior_x_m;
        prior.y_m = start_.prior_y_m;
        prior.sigma_m = start_.prior_sigma_m;
        prior.z_m = start_.prior_z_m;
        prior.heading_rad = start_.prior_heading_rad;
        GuidanceConfig g;
        g.method_id = config_.method_id;
        g.dt_s = start_.guidance_period_s;
        g.dock_speed_mps = start_.dock_speed_mps;
        g.yaw_rate_max_radps = config_.control.yaw_rate_max_radps;
        g.law_settings = config_.settings;
        g.pil = config_.pil;
        const StationEstimate mode = parse_station_estimate(start_.station_estimate);
        // the navigation's rows of the settings (the sensors' are the plant's); with
        // navigation.information=truth the navigation passes PLANT_TRUTH at every level
        const SensingConfig sensing = sensing_config(config_.settings);
        const bool truth = start_.level >= 2 && sensing.information == static_cast<int>(NavigationInformation::Truth);
        side_.reset(
            new VehicleSide(bus_, start_.level, prior, mode, g, config_.control, true, sensing.navigation, truth));
        if (start_.level == 1 || truth) {
            link_.inbound<dock::plant_truth_t>(bus_, channel::kPlantTruth);
            inputs_ = {channel::kPlantTruth};
        } else {
            link_.inbound<dock::usbl_fix_t>(bus_, channel::kUsblFix);
            link_.inbound<dock::dvl_t>(bus_, channel::kDvl);
            link_.inbound<dock::ahrs_depth_t>(bus_, channel::kAhrsDepth);
            inputs_ = {channel::kUsblFix, channel::kDvl, channel::kAhrsDepth};
        }
        link_.forward_from(bus_);
        serving_ = true;
        // The plant paces itself at realtime_factor: a tick may take a control period of wall
        // time divided by it, plus the timeout.
        wait_ms_ = config_.peer_timeout_ms;
        if (start_.realtime_factor > 0.0) {
            wait_ms_ += static_cast<int>(std::ceil(start_.control_period_s / start_.realtime_factor * 1000.0));
        }
    }

    bool reply(int8_t kind, std::int64_t tick, std::int64_t utime, const std::string& text) {
        dock::vehicle_state_t m{};
        m.run_id = start_.run_id;
        m.kind = kind;
        m.tick = tick;
        m.utime = utime;
        m.outputs_sent = link_.messages_sent();
        m.method_id = static_cast<int8_t>(config_.method_id);
        m.law_settings = config_.settings_text;
        m.guidance = guidance_kind(config_.pil);
        m.text = text;
        return link_.send(channel::kVehicleState, m);
    }

    VehicleServerResult refuse(const std::string& why) {
        (void)reply(dock::vehicle_state_t::KIND_REFUSED, 0, 0, why);
        result_.end = VehicleServerEnd::Refused;
        result_.text = why;
        return result_;
    }
    VehicleServerResult failed(const std::string& why) {
        result_.end = VehicleServerEnd::Failed;
        result_.text = why;
        return result_;
    }
    VehicleServerResult abort(const std::string& why) {
        (void)reply(dock::vehicle_state_t::KIND_ABORT, next_tick_, 0, why);
        return failed(why);
    }

    std::int64_t inputs_received() const {
        std::int64_t n = 0;
        for (const char* c : inputs_)
            n += link_.received(c);
        return n;
    }

    VehicleServerResult serve() {
        Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(wait_ms_);
        for (;;) {
            while (!steps_.empty()) {
                const dock::sim_step_t m = steps_.front();
                steps_.pop_front();
                if (m.kind == dock::sim_step_t::KIND_END) {
                    result_.end = VehicleServerEnd::Finished;
                    result_.outcome = m.outcome;
                    result_.outcome_name = m.outcome_name;
                    result_.text = "the plant ended the run: " + m.outcome_name;
                    return result_;
                }
                if (m.kind != dock::sim_step_t::KIND_TICK) {
                    return abort("SIM_STEP of unknown kind " + std::to_string(m.kind));
                }
                if (m.tick != next_tick_) {
                    return abort("tick " + std::to_string(m.tick) + " arrived, tick " + std::to_string(next_tick_) +
                                 " was due");
                }
                const std::int64_t got = inputs_received();
                if (got != m.inputs_sent) {
                    return abort("lost input messages: by tick " + std::to_string(m.tick) + " the plant sent " +
                                 std::to_string(m.inputs_sent) + ", " + std::to_string(got) + " arrived");
                }
                if (!tick(m)) return result_;
                deadline = Clock::now() + std::chrono::milliseconds(wait_ms_);
            }
            if (repeated_start_) {
                repeated_start_ = false;
                if (result_.ticks == 0 && !reply(dock::vehicle_state_t::KIND_READY, 0, 0, "")) {
                    return failed(link_.failure());
                }
            }
            const int r = link_.handle(remaining_ms(deadline));
            if (r < 0) return failed(link_.failure());
            if (r == 0 && steps_.empty() && Clock::now() >= deadline) {
                result_.end = VehicleServerEnd::PlantLost;
                result_.text = "the plant stopped: no SIM_STEP within " + std::to_string(wait_ms_) + " ms after " +
                               (result_.ticks ? "tick " + std::to_string(next_tick_ - 1) : std::string("READY"));
                return result_;
            }
        }
    }

    // One tick: the inputs queued on the bus are delivered, the vehicle side steps and its
    // messages go out, then DONE (or FAULT when the firmware's law failed, LINK_FAULT when its link did).
    bool tick(const dock::sim_step_t& m) {
        try {
            bus_.drain();
            side_->tick(m.utime, m.guidance_tick != 0);
            bus_.drain();
        } catch (const GuidanceFault& e) {
            result_.guidance_fault = e.what();
            result_.guidance_fault_is_link = e.link();
            // FAULT: the law on the target failed (guidance_fault); LINK_FAULT: its link or the
            // emulator did (link_fault), so the plant ends the run with the same outcome as in-process.
            const int8_t kind = e.link() ? dock::vehicle_state_t::KIND_LINK_FAULT : dock::vehicle_state_t::KIND_FAULT;
            if (!reply(kind, m.tick, m.utime, e.what())) {
                failed(link_.failure());
                return false;
            }
            ++next_tick_;
            return true;
        } catch (const std::exception& e) {
            abort(std::string("the vehicle side failed: ") + e.what());
            return false;
        }
        if (link_.broken() || !reply(dock::vehicle_state_t::KIND_DONE, m.tick, m.utime, "")) {
            failed(link_.failure());
            return false;
        }
        ++next_tick_;
        ++result_.ticks;
        result_.last_utime = m.utime;
        return true;
    }

    LcmLink link_;  // first: the bus and the vehicle side go before it
    const VehicleServerConfig& config_;
    VehicleServerResult result_;
    dock::sim_start_t start_{};
    bool have_start_ = false;
    bool repeated_start_ = false;
    bool serving_ = false;
    std::deque<dock::sim_step_t> steps_;
    Bus bus_;
    std::unique_ptr<VehicleSide> side_;
    std::vector<const char*> inputs_;
    std::int64_t next_tick_ = 0;
    int wait_ms_ = 0;
};

}  // namespace

std::string guidance_kind(const PilEndpoint& pil) { return pil.enabled() ? "pil" : "host"; }

VehicleServerResult serve_vehicle_run(const std::string& lcm_url, const VehicleServerConfig& config) {
    Server server(lcm_url, config);
    return server.run();
}

}  // namespace sil
