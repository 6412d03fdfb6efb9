// The vehicle computer's guidance stage: the only SIL part that talks to libdock (its .cpp is the
// only SIL file that includes a libdock header). It builds the law of a method with libdock's
// defaults (dock_law_default_params + init), converts each dock::nav_estimate_t to the law's
// float dock_input_t in one place (double -> float), runs dock_law_step at the guidance rate and
// returns the result as a dock::guidance_ref_t (method, mode, flags, status, references).
// With a PIL endpoint the step runs on the firmware instead (docs/pil.md): the same params, sent
// row by row from libdock's descriptor table, and the same dock_input_t, over sil::PilLink.
// With the go-around supervisor (libdock/go_around.h, docs/go-around.md) the law's step goes
// through dock_go_around_step, which wraps the law through the dispatcher; with PIL too, on the
// firmware (its rows sent after the law's, docs/pil.md). The method "hold" (kHoldMethodId,
// docs/regions.md) runs no law: every step returns the configured heading and u_dock as
// references, mode 0, status DOCK_OK.
#pragma once

#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <dock/guidance_ref_t.hpp>
#include <dock/nav_estimate_t.hpp>

#include "sil/pil/pil_config.hpp"
#include "sil/vehicle/law_settings.hpp"

namespace sil {

struct GuidanceConfig {
    int method_id = 0;                  ///< dock_method_t 1..method_count(), or kHoldMethodId (no law, below)
    double dt_s = 0.1;                  ///< guidance period (10 Hz) [s]
    double dock_speed_mps = 1.0;        ///< u_dock given to the law every step [m/s], > 0
    double yaw_rate_max_radps = 0.2;    ///< r_max of the low-level controller, given to the touchdown law [rad/s]
    std::vector<Setting> law_settings;  ///< the run's settings; the rows of this method's table are applied
                                        ///< after libdock's defaults (the bench's tables are not the law's)
    PilEndpoint pil;                    ///< processor-in-the-loop: when pil.enabled(), the law runs on the firmware
    bool go_around = false;             ///< wrap the law in the go-around supervisor
    std::vector<SupervisorSetting> supervisor_settings;  ///< the supervisor's parameters away from its defaults
    /// kHoldMethodId: the constant heading reference [rad] (the run's start heading); with it the
    /// surge reference is dock_speed_mps and no law runs (no PIL, no supervisor, no law settings).
    /// NaN until set: a hold without a heading (dock-vehicle's --method hold) is refused.
    double hold_heading_rad = std::numeric_limits<double>::quiet_NaN();
};

/// A processor-in-the-loop failure during a step; what() names it in one line. link(): the link
/// or the emulator failed (the run's outcome is link_fault), else the law on the target did
/// (guidance_fault).
class GuidanceFault : public std::runtime_error {
  public:
    GuidanceFault(const std::string& what, bool link) : std::runtime_error(what), link_(link) {}
    bool link() const { return link_; }

  private:
    bool link_ = false;
};

class GuidanceAdapter {
  public:
    /// Builds and initialises the law. Throws std::invalid_argument for an unknown method, a bad
    /// period / speed / r_max, or parameters libdock refuses (the message names the status).
    explicit GuidanceAdapter(const GuidanceConfig& config);
    ~GuidanceAdapter();
    GuidanceAdapter(const GuidanceAdapter&) = delete;
    GuidanceAdapter& operator=(const GuidanceAdapter&) = delete;

    /// One law step on the estimate; the reference is stamped with nav.utime. A step that libdock
    /// rejects returns its safe output with the (negative) status and DOCK_FLAG_INPUT_INVALID.
    /// PIL: the first step starts the firmware; a link or firmware failure throws GuidanceFault.
    dock::guidance_ref_t step(const dock::nav_estimate_t& nav);

    /// Resets the law's integrators and phase (and the supervisor's).
    void reset();

    /// Approaches begun so far: 1 without the supervisor; with it 1 + the hand-backs at the
    /// stand-off point seen in the outputs (a step whose mode leaves DOCK_MODE_GA_OUTBOUND).
    int attempts() const;

    const GuidanceConfig& config() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sil
