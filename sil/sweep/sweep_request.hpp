// What a sweep asks for: its request (levels, methods, current grid, trials, start pose, law
// settings, station estimate), the identity of each run, and the work list in execution order,
// computed item by item from an index (nothing of the size of the sweep is held in memory).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <dock/run_result_t.hpp>

#include "sil/run/run_spec.hpp"

namespace sil {

/// Largest number of runs in one request: 2,000,000 (20.6 times the protocol's 97,200). Its
/// results log is about 0.8 GB (393 bytes per event, measured) and its resume state 2 MB.
constexpr std::size_t kMaxRunCount = 2000000;
/// Largest number of points of the current grid (current_index is an int16 in run_result_t).
constexpr std::size_t kMaxGridSize = 32767;

/// The identity of one run inside a sweep: what its seed derives from.
struct RunKey {
    int level = 0;
    int method_id = 0;
    int current_index = 0;
    int trial = 0;
    bool operator<(const RunKey& o) const;
    bool operator==(const RunKey& o) const;
    bool operator!=(const RunKey& o) const { return !(*this == o); }
};
/// "level:method-name:current_index:trial", e.g. "3:pgcc:40:7" (the --log-run syntax).
std::string to_string(const RunKey& key);
/// Parses "level:method:current_index:trial" (method by name or id); throws std::invalid_argument.
RunKey parse_run_key(const std::string& text);

/// What a sweep asks for. The current grid is the product of the two axes:
/// current_index = i_u * currents_v_mps.size() + i_v, u_c = currents_u_mps[i_u], v_c = currents_v_mps[i_v].
struct SweepRequest {
    std::vector<int> levels;             ///< benchmark levels, each 1..3, no repeats
    std::vector<int> method_ids;         ///< dock_method_t ids, each 1..method_count() (methods.hpp), no repeats
    std::vector<double> currents_u_mps;  ///< grid axis u_c (in {D}, x), ascending [m/s]
    std::vector<double> currents_v_mps;  ///< grid axis v_c (in {D}, y), ascending [m/s]
    int trials = 0;                      ///< trials per (level, method, current), >= 1
    double start_x_m = -300.0;           ///< nominal start position in {D}, x [m]
    double start_y_m = 0.0;              ///< nominal start position in {D}, y [m]
    double start_heading_rad = 0.0;      ///< nominal start heading [rad]
    std::vector<Setting> law_settings;   ///< every --set, the laws' and the bench's (normalised: table order)
    std::string station_estimate =
        "fixes";  ///< Levels 2/3 station position source: "fixes", "fixes-gated" or "filtered"
    std::string guidance =
        "host";  ///< where the laws run: "host" (libdock in the bench) or "pil" (the firmware, docs/pil.md)
    std::string pil_firmware_sha256;  ///< guidance "pil": the firmware image's identity (SHA-256, hex); else empty
    std::string supervisor;           ///< "" (the laws alone) or "go-around" (docs/go-around.md)
    std::vector<SupervisorSetting> supervisor_settings;  ///< the supervisor's parameters away from its defaults

    std::size_t grid_size() const { return currents_u_mps.size() * currents_v_mps.size(); }
    /// levels x methods x grid x trials (saturates at SIZE_MAX instead of wrapping).
    std::size_t run_count() const;
};

/// The survey's protocol (docs/conventions.md): 9 x 9 grid -0.4..0.4 step 0.1 on both axes,
/// 50 trials, every method of libdock's table, levels 1, 2, 3, start (-300, 0, 0): 81 x 50 x 3 =
/// 12,150 runs per method (97,200 with the eight methods; the survey's seven made 85,050).
SweepRequest protocol_request();
/// The protocol's grid axis: -0.4, -0.3, ..., 0.4 [m/s].
std::vector<double> protocol_current_axis();

/// Parses a grid axis: "LO:HI:STEP" (inclusive, HI must be reached within 1e-9) or a list
/// "a,b,c"; "protocol" is the survey's axis. Values are rounded to 1e-9 m/s, sorted ascending,
/// must be finite, distinct and within +-5 m/s. Throws std::invalid_argument with the reason.
std::vector<double> parse_current_axis(const std::string& text);

/// Checks a whole request before anything is written: levels, methods, axes, trials, the run
/// count (<= kMaxRunCount), and the run spec of the start pose at every requested level
/// (sil::check_run_spec: the nose rule, the 5 km box, the time-limit cap). Throws
/// std::invalid_argument naming the problem.
void validate_request(const SweepRequest& request);

/// One entry of the work list.
struct WorkItem {
    RunKey key;
    double current_x_mps = 0.0;
    double current_y_mps = 0.0;
};

/// The work list in execution order, computed from an index: trial-major (every (level, method,
/// current) gets trial 0 before any gets trial 1, so a partial sweep is an evenly thinned full
/// one), and within a trial the levels in descending order (Level 3, the slowest, first; short
/// Level 1 runs fill the end), then methods as requested, then the current grid by index.
class WorkList {
  public:
    /// Validates the request (validate_request) and keeps a copy of it.
    explicit WorkList(const SweepRequest& request);
    std::size_t size() const { return size_; }
    /// The item at position n < size().
    WorkItem at(std::size_t n) const;
    /// The position of a key in the list, or false when the key is not a run of the request.
    bool position_of(const RunKey& key, std::size_t* n) const;
    const SweepRequest& request() const { return request_; }

  private:
    SweepRequest request_;
    std::vector<int> levels_desc_;
    std::size_t size_ = 0;
    std::size_t per_trial_ = 0;
};

/// The RunSpec of a work item (dock speed and time limit left at the level's defaults).
RunSpec make_run_spec(const SweepRequest& request, const WorkItem& item);

/// The identity of a result message.
RunKey key_of(const dock::run_result_t& result);

}  // namespace sil
