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

/// The kinds of request (docs/regions.md). A protocol sweep's work list is levels x methods x
/// currents x trials from one start pose (the default; its manifest has no "kind" key). A region
/// study's adds a grid of start states: start_index = (i_d * n_offsets + i_o) * n_headings + i_h,
/// and a run's trial field is k * start_state_count() + start_index (k the trial of that start
/// state), so its identity (level, method, current index, trial) fixes its start pose and seed.
namespace sweep_kind {
constexpr const char* kProtocol = "protocol";
/// Part 1: method hold, the nose start_distance ahead of the mouth plane at lateral offset y.
constexpr const char* kEntranceRegion = "entrance-region";
/// Part 2: the laws, {B} at (-distance, offset) with the heading.
constexpr const char* kRegionOfAttraction = "region-of-attraction";
}  // namespace sweep_kind

/// The start pose of a region study's start state, in {D}.
struct StartPose {
    double x_m = 0.0;
    double y_m = 0.0;
    double heading_rad = 0.0;
};

/// What a sweep asks for. The current grid is the product of the two axes:
/// current_index = i_u * currents_v_mps.size() + i_v, u_c = currents_u_mps[i_u], v_c = currents_v_mps[i_v].
struct SweepRequest {
    std::string kind = sweep_kind::kProtocol;  ///< sweep_kind:: (docs/regions.md)
    std::vector<int> levels;                   ///< benchmark levels, each 1..3, no repeats
    std::vector<int> method_ids;               ///< dock_method_t ids, each 1..method_count() (methods.hpp), no repeats
    std::vector<double> currents_u_mps;        ///< grid axis u_c (in {D}, x), ascending [m/s]
    std::vector<double> currents_v_mps;        ///< grid axis v_c (in {D}, y), ascending [m/s]
    int trials = 0;                            ///< trials per (level, method, current), >= 1
    double start_x_m = -300.0;                 ///< nominal start position in {D}, x [m]
    double start_y_m = 0.0;                    ///< nominal start position in {D}, y [m]
    double start_heading_rad = 0.0;            ///< nominal start heading [rad]
    std::vector<Setting> law_settings;         ///< every --set, the laws' and the bench's (normalised: table order)
    std::string station_estimate =
        "fixes";  ///< Levels 2/3 station position source: "fixes", "fixes-gated" or "filtered"
    std::string guidance =
        "host";  ///< where the laws run: "host" (libdock in the bench) or "pil" (the firmware, docs/pil.md)
    std::string pil_firmware_sha256;  ///< guidance "pil": the firmware image's identity (SHA-256, hex); else empty
    std::string supervisor;           ///< "" (the laws alone) or "go-around" (docs/go-around.md)
    std::vector<SupervisorSetting> supervisor_settings;  ///< the supervisor's parameters away from its defaults
    // The region kinds' start grid (empty for a protocol sweep), each axis ascending:
    std::vector<double> start_distances_m;   ///< region-of-attraction: {B}'s distance behind the station centre,
                                             ///< x = -d [m]; entrance-region: one value, the nose's distance in
                                             ///< front of the mouth plane [m]
    std::vector<double> start_offsets_m;     ///< lateral offset y [m] ({B}'s; entrance-region: the nose's)
    std::vector<double> start_headings_deg;  ///< start heading [deg] (the run's heading_rad = deg * pi / 180)

    bool is_region() const { return kind != sweep_kind::kProtocol; }
    /// Start states per (level, method, current): 1 for a protocol sweep.
    std::size_t start_state_count() const;
    std::size_t grid_size() const { return currents_u_mps.size() * currents_v_mps.size(); }
    /// levels x methods x grid x start states x trials (saturates at SIZE_MAX instead of wrapping).
    std::size_t run_count() const;
};

/// The start pose of start state `start_index` of a region request (docs/regions.md):
/// entrance-region: nose at (-0.70 - d, y), {B} = nose - 0.8 (cos psi, sin psi);
/// region-of-attraction: {B} at (-d, y). Throws std::out_of_range for an index beyond the grid.
StartPose region_start_pose(const SweepRequest& request, std::size_t start_index);

/// The defaults of a region kind's start axes (docs/regions.md): entrance-region 3 m, offsets
/// -1:1:0.25 m, headings -30:30:10 deg; region-of-attraction distances 20:60:20 m, offsets
/// -10:10:5 m, headings -45:45:15 deg.
void set_region_defaults(SweepRequest* request);

/// Parses a start axis, by parse_current_axis's rules ("LO:HI:STEP" inclusive or a list; values
/// rounded to 1e-9, ascending, finite, distinct), with `what` naming it in messages and |v| <= max_abs.
std::vector<double> parse_start_axis(const std::string& text, const std::string& what, double max_abs);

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
    long start_index = -1;  ///< region kinds: the start state (key.trial % start states); -1 otherwise
    int start_trial = 0;    ///< region kinds: the trial of that start state (key.trial / start states)
    StartPose start;        ///< the run's nominal start pose (the request's for a protocol sweep)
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
    std::size_t starts_ = 1;
};

/// The RunSpec of a work item (dock speed and time limit left at the level's defaults).
RunSpec make_run_spec(const SweepRequest& request, const WorkItem& item);

/// The identity of a result message.
RunKey key_of(const dock::run_result_t& result);

}  // namespace sil
