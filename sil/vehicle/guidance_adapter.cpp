// The guidance stage of the vehicle computer: see sil/vehicle/guidance_adapter.hpp.
// With sil/vehicle/methods.cpp and law_settings.cpp, the only SIL sources that include libdock.
#include "sil/vehicle/guidance_adapter.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "libdock/dock_law.h"  // C header with its own extern "C" guard
#include "libdock/dock_params.h"
#include "libdock/go_around.h"
#include "sil/pil/pil_session.hpp"
#include "sil/vehicle/methods.hpp"

namespace sil {

namespace {

std::string status_text(dock_status_t st) {
    switch (st) {
    case DOCK_OK: return "DOCK_OK";
    case DOCK_E_NULL: return "DOCK_E_NULL";
    case DOCK_E_PARAM_NONFINITE: return "DOCK_E_PARAM_NONFINITE";
    case DOCK_E_PARAM_RANGE: return "DOCK_E_PARAM_RANGE";
    case DOCK_E_PARAM_ORDER: return "DOCK_E_PARAM_ORDER";
    case DOCK_E_INPUT_NONFINITE: return "DOCK_E_INPUT_NONFINITE";
    case DOCK_E_INPUT_RANGE: return "DOCK_E_INPUT_RANGE";
    case DOCK_E_STATE: return "DOCK_E_STATE";
    case DOCK_E_UNKNOWN_METHOD: return "DOCK_E_UNKNOWN_METHOD";
    }
    return "status " + std::to_string(static_cast<int>(st));
}

// The one place where the double-precision estimate becomes the law's float input.
dock_input_t to_dock_input(const dock::nav_estimate_t& nav, double dock_speed_mps) {
    dock_input_t in{};
    in.x_m = static_cast<float>(nav.x_m);
    in.y_m = static_cast<float>(nav.y_m);
    in.heading_rad = static_cast<float>(nav.heading_rad);
    in.vel_x_mps = static_cast<float>(nav.vel_x_mps);
    in.vel_y_mps = static_cast<float>(nav.vel_y_mps);
    in.yaw_rate_radps = static_cast<float>(nav.yaw_rate_radps);
    in.current_x_mps = static_cast<float>(nav.current_x_mps);
    in.current_y_mps = static_cast<float>(nav.current_y_mps);
    in.dock_speed_mps = static_cast<float>(dock_speed_mps);
    return in;
}

// The firmware's view of dock_input_t: the same floats, in the same order.
pil::StepInput pil_input_of(const dock_input_t& in) {
    pil::StepInput p;
    p.x_m = in.x_m;
    p.y_m = in.y_m;
    p.heading_rad = in.heading_rad;
    p.vel_x_mps = in.vel_x_mps;
    p.vel_y_mps = in.vel_y_mps;
    p.yaw_rate_radps = in.yaw_rate_radps;
    p.current_x_mps = in.current_x_mps;
    p.current_y_mps = in.current_y_mps;
    p.dock_speed_mps = in.dock_speed_mps;
    return p;
}

// The method without a law: a finite heading and speed, and nothing a law would take.
void check_hold(const GuidanceConfig& c) {
    if (!(std::isfinite(c.hold_heading_rad) && std::fabs(c.hold_heading_rad) <= 4.0)) {
        throw std::invalid_argument("guidance: hold needs a finite heading within +-pi");
    }
    if (!(std::isfinite(c.dock_speed_mps) && c.dock_speed_mps > 0.0)) {
        throw std::invalid_argument("guidance: dock_speed_mps must be finite and > 0");
    }
    if (c.pil.enabled()) throw std::invalid_argument("guidance: hold runs no law, so none runs on the PIL firmware");
    if (c.go_around || !c.supervisor_settings.empty()) {
        throw std::invalid_argument("guidance: hold runs no law for the go-around supervisor to wrap");
    }
}

}  // namespace

struct GuidanceAdapter::Impl {
    GuidanceConfig config;
    dock_law_params_t params{};
    dock_law_state_t state{};
    dock_go_around_params_t ga_params{};  // the supervisor (config.go_around)
    dock_go_around_state_t ga_state{};
    std::int32_t last_mode = DOCK_MODE_UNINIT;
    int attempts = 1;
    std::unique_ptr<PilSession> pil;  // processor-in-the-loop: the law runs on the firmware

    // Every row of the law's parameter table as (index, value): what the firmware is sent.
    std::vector<pil::ParamValue> param_rows() const {
        const dock_param_desc_t* table = nullptr;
        uint32_t count = 0;
        std::vector<pil::ParamValue> rows;
        if (dock_law_param_table(params.method, &table, &count) == DOCK_OK) {
            for (uint32_t i = 0; i < count; ++i) {
                float v = 0.0f;
                (void)dock_law_param_get(&params, i, &v);  // a row of the table: cannot fail
                rows.push_back(pil::ParamValue{static_cast<std::uint16_t>(i), v});
            }
        }
        return rows;
    }

    // Every row of the supervisor's parameter table as (index, value): what the firmware is sent.
    std::vector<pil::ParamValue> supervisor_rows() const {
        const dock_param_desc_t* table = nullptr;
        uint32_t count = 0;
        std::vector<pil::ParamValue> rows;
        if (dock_go_around_param_table(&table, &count) == DOCK_OK) {
            for (uint32_t i = 0; i < count; ++i) {
                float v = 0.0f;
                (void)dock_param_table_get(table, count, &ga_params, i, &v);  // a row of the table: cannot fail
                rows.push_back(pil::ParamValue{static_cast<std::uint16_t>(i), v});
            }
        }
        return rows;
    }
};

GuidanceAdapter::GuidanceAdapter(const GuidanceConfig& config) : impl_(new Impl) {
    impl_->config = config;
    if (config.method_id == kHoldMethodId) {
        check_hold(config);  // no law to build
        return;
    }
    if (config.method_id < DOCK_METHOD_FIRST || config.method_id > DOCK_METHOD_LAST) {
        throw std::invalid_argument("guidance: unknown method id " + std::to_string(config.method_id) +
                                    " (valid: " + method_id_range() + ")");
    }
    if (!(std::isfinite(config.dt_s) && config.dt_s > 0.0)) {
        throw std::invalid_argument("guidance: dt_s must be finite and > 0");
    }
    if (!(std::isfinite(config.dock_speed_mps) && config.dock_speed_mps > 0.0)) {
        throw std::invalid_argument("guidance: dock_speed_mps must be finite and > 0");
    }
    if (!(std::isfinite(config.yaw_rate_max_radps) && config.yaw_rate_max_radps > 0.0)) {
        throw std::invalid_argument("guidance: yaw_rate_max_radps must be finite and > 0");
    }
    const dock_method_t m = static_cast<dock_method_t>(config.method_id);
    dock_status_t st = dock_law_default_params(m, static_cast<float>(config.dt_s), &impl_->params);
    if (st == DOCK_OK && m == DOCK_METHOD_TOUCHDOWN) {
        // The touchdown law plans its final alignment with the vehicle's yaw-rate limit.
        impl_->params.u.touchdown.yaw_rate_max_radps = static_cast<float>(config.yaw_rate_max_radps);
    }
    for (const Setting& s : config.law_settings) {  // --set of this law's table, after the defaults
        if (st == DOCK_OK && s.table_id == config.method_id) {
            st = dock_law_param_set(&impl_->params, s.index, static_cast<float>(s.value));
        }
    }
    if (st == DOCK_OK) {
        st = dock_law_init(&impl_->state, &impl_->params);
    }
    if (st != DOCK_OK) {
        throw std::invalid_argument("guidance: libdock refused method " + std::to_string(config.method_id) + ": " +
                                    status_text(st));
    }
    if (config.go_around) {
        const dock_param_desc_t* rows = nullptr;
        uint32_t count = 0;
        (void)dock_go_around_param_table(&rows, &count);
        st = dock_go_around_default_params(&impl_->ga_params);
        impl_->ga_params.dt_s = static_cast<float>(config.dt_s);
        // The U-turn's reach comes from the vehicle's yaw-rate limit (as the touchdown law's r_max).
        impl_->ga_params.turn_rate_radps = static_cast<float>(config.yaw_rate_max_radps);
        for (const SupervisorSetting& s : config.supervisor_settings) {
            if (st == DOCK_OK) st = dock_param_table_set(rows, count, &impl_->ga_params, s.index, s.value);
        }
        if (st == DOCK_OK) st = dock_go_around_init(&impl_->ga_state, &impl_->ga_params);
        if (st != DOCK_OK) {
            throw std::invalid_argument("guidance: libdock refused the go-around supervisor's parameters: " +
                                        status_text(st));
        }
    } else if (!config.supervisor_settings.empty()) {
        throw std::invalid_argument("guidance: supervisor settings without the go-around supervisor");
    }
    if (config.pil.enabled()) {
        impl_->pil.reset(new PilSession(config.pil, static_cast<std::uint8_t>(config.method_id), impl_->param_rows(),
                                        config.go_around ? PIL_SUPERVISOR_GO_AROUND : PIL_SUPERVISOR_NONE,
                                        config.go_around ? impl_->supervisor_rows() : std::vector<pil::ParamValue>{}));
    }
}

GuidanceAdapter::~GuidanceAdapter() = default;

const GuidanceConfig& GuidanceAdapter::config() const { return impl_->config; }

int GuidanceAdapter::attempts() const { return impl_->attempts; }

void GuidanceAdapter::reset() {
    if (impl_->config.method_id == kHoldMethodId) return;  // no law, nothing to reset
    (void)dock_law_reset(&impl_->state);
    if (impl_->config.go_around) (void)dock_go_around_reset(&impl_->ga_state);
    impl_->last_mode = DOCK_MODE_UNINIT;
    impl_->attempts = 1;
    if (impl_->pil) {
        try {
            (void)impl_->pil->reset();
        } catch (const PilError& e) {
            throw GuidanceFault(e.what(), pil_failure_is_link(e.failure()));
        }
    }
}

dock::guidance_ref_t GuidanceAdapter::step(const dock::nav_estimate_t& nav) {
    if (impl_->config.method_id == kHoldMethodId) {  // no law: the constant references
        dock::guidance_ref_t ref{};
        ref.utime = nav.utime;
        ref.method = static_cast<int8_t>(kHoldMethodId);
        ref.heading_ref_rad = impl_->config.hold_heading_rad;
        ref.surge_ref_mps = impl_->config.dock_speed_mps;
        ref.dock_speed_mps = impl_->config.dock_speed_mps;
        return ref;
    }
    const dock_input_t in = to_dock_input(nav, impl_->config.dock_speed_mps);
    dock_output_t out{};
    dock_status_t st = DOCK_OK;
    if (impl_->pil) {
        try {
            const pil::StepReply r = impl_->pil->step(pil_input_of(in));
            out = dock_output_t{r.heading_ref_rad, r.surge_ref_mps, r.mode, r.flags};
            st = static_cast<dock_status_t>(r.status);
        } catch (const PilError& e) {
            throw GuidanceFault(e.what(), pil_failure_is_link(e.failure()));
        }
    } else if (impl_->config.go_around) {
        st = dock_go_around_step(&impl_->ga_state, &impl_->ga_params, &impl_->state, &impl_->params, &in, &out);
    } else {
        st = dock_law_step(&impl_->state, &impl_->params, &in, &out);
    }
    if (st == DOCK_OK) {
        if (impl_->last_mode == DOCK_MODE_GA_OUTBOUND && out.mode != DOCK_MODE_GA_OUTBOUND) ++impl_->attempts;
        impl_->last_mode = out.mode;
    }
    dock::guidance_ref_t ref{};
    ref.utime = nav.utime;
    ref.method = static_cast<int8_t>(impl_->config.method_id);
    ref.mode = static_cast<int16_t>(out.mode);
    ref.flags = static_cast<int32_t>(out.flags);
    ref.status = static_cast<int16_t>(st);
    ref.heading_ref_rad = static_cast<double>(out.heading_ref_rad);
    ref.surge_ref_mps = static_cast<double>(out.surge_ref_mps);
    ref.dock_speed_mps = impl_->config.dock_speed_mps;
    return ref;
}

}  // namespace sil
