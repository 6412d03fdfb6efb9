// Sweep requests, run identities and the work list: see sil/sweep/sweep_request.hpp.
#include "sil/sweep/sweep_request.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "sil/base/angle.hpp"
#include "sil/base/text.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/run/settings.hpp"
#include "sil/vehicle/methods.hpp"

namespace sil {

namespace {

constexpr double kAxisStepsPerMps = 1e9;  // grid values are rounded to 1e-9 m/s
constexpr double kAxisTolerance = 1e-9;   // currents compare equal within this [m/s]
constexpr double kMaxCurrent = 5.0;       // sanity bound on a grid value [m/s]

double quantize(double v) {
    const double q = std::round(v * kAxisStepsPerMps) / kAxisStepsPerMps;  // the double nearest to k nm/s
    return q == 0.0 ? 0.0 : q;                                             // no "-0"
}

std::size_t mul_sat(std::size_t a, std::size_t b) {
    if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a) return std::numeric_limits<std::size_t>::max();
    return a * b;
}

}  // namespace

// ---- names and keys -------------------------------------------------------------------------

bool RunKey::operator<(const RunKey& o) const {
    if (level != o.level) return level < o.level;
    if (method_id != o.method_id) return method_id < o.method_id;
    if (current_index != o.current_index) return current_index < o.current_index;
    return trial < o.trial;
}

bool RunKey::operator==(const RunKey& o) const {
    return level == o.level && method_id == o.method_id && current_index == o.current_index && trial == o.trial;
}

std::string to_string(const RunKey& key) {
    std::string method;
    try {
        method = method_name(key.method_id);
    } catch (const std::invalid_argument&) {
        method = "method" + std::to_string(key.method_id);
    }
    return std::to_string(key.level) + ":" + method + ":" + std::to_string(key.current_index) + ":" +
           std::to_string(key.trial);
}

RunKey parse_run_key(const std::string& text) {
    const std::string what = "run '" + text + "' (want level:method:current_index:trial, e.g. 3:pgcc:40:7)";
    const std::vector<std::string> parts = split(text, ':');
    if (parts.size() != 4) throw std::invalid_argument("malformed " + what);
    RunKey key;
    long long v = 0;
    if (!parse_int(parts[0], 1, 3, &v)) throw std::invalid_argument("bad level in " + what);
    key.level = static_cast<int>(v);
    if (parse_int(parts[1], 1, method_count(), &v)) {
        key.method_id = static_cast<int>(v);
    } else {
        key.method_id = method_id(parts[1]);
    }
    if (!parse_int(parts[2], 0, 32767, &v)) throw std::invalid_argument("bad current index in " + what);
    key.current_index = static_cast<int>(v);
    if (!parse_int(parts[3], 0, 2147483647LL, &v)) throw std::invalid_argument("bad trial in " + what);
    key.trial = static_cast<int>(v);
    return key;
}

// ---- requests -------------------------------------------------------------------------------

std::size_t SweepRequest::run_count() const {
    std::size_t n = mul_sat(levels.size(), method_ids.size());
    n = mul_sat(n, mul_sat(currents_u_mps.size(), currents_v_mps.size()));
    n = mul_sat(n, start_state_count());
    return mul_sat(n, static_cast<std::size_t>(std::max(trials, 0)));
}

std::vector<double> protocol_current_axis() {
    std::vector<double> axis;
    for (int i = -4; i <= 4; ++i)
        axis.push_back(quantize(0.1 * i));
    return axis;
}

SweepRequest protocol_request() {
    SweepRequest r;
    r.levels = {1, 2, 3};
    for (int m = 1; m <= method_count(); ++m)
        r.method_ids.push_back(m);
    r.currents_u_mps = protocol_current_axis();
    r.currents_v_mps = protocol_current_axis();
    r.trials = 50;
    return r;
}

namespace {

// One grid axis by the current axis's rules; `what` names it, values within +-max_abs [unit].
std::vector<double> parse_axis(const std::string& text, const std::string& what, double max_abs,
                               const std::string& unit) {
    const std::string t = trim(text);
    std::vector<double> values;
    if (t.find(':') != std::string::npos) {
        const std::vector<std::string> p = split(t, ':');
        double lo = 0, hi = 0, step = 0;
        if (p.size() != 3 || !parse_double(p[0], &lo) || !parse_double(p[1], &hi) || !parse_double(p[2], &step)) {
            throw std::invalid_argument("malformed " + what + " (want LO:HI:STEP, e.g. -0.4:0.4:0.1, or a list a,b,c)");
        }
        if (!(step > 0.0)) throw std::invalid_argument(what + ": STEP must be > 0");
        if (hi < lo) throw std::invalid_argument(what + ": HI must be >= LO");
        const double n_round = std::round((hi - lo) / step);
        if (std::fabs(lo + n_round * step - hi) > kAxisTolerance) {
            throw std::invalid_argument(what + ": LO + k*STEP never lands on HI");
        }
        if (n_round > static_cast<double>(kMaxGridSize) - 1.0) throw std::invalid_argument(what + ": too many values");
        for (long i = 0; i <= static_cast<long>(n_round); ++i)
            values.push_back(quantize(lo + static_cast<double>(i) * step));
    } else {
        const std::vector<std::string> parts = split(t, ',');
        if (parts.size() > kMaxGridSize) throw std::invalid_argument(what + ": too many values");
        for (const std::string& s : parts) {
            double v = 0;
            if (!parse_double(s, &v))
                throw std::invalid_argument("malformed " + what + ": '" + s + "' is not a number");
            values.push_back(quantize(v));
        }
    }
    std::sort(values.begin(), values.end());
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!(std::fabs(values[i]) <= max_abs)) {
            throw std::invalid_argument(what + ": " + format_number(values[i]) + " " + unit + " is beyond +-" +
                                        format_number(max_abs) + " " + unit);
        }
        if (i > 0 && values[i] - values[i - 1] < kAxisTolerance) {
            throw std::invalid_argument(what + ": value " + format_number(values[i]) + " repeats");
        }
    }
    return values;
}

// Largest number of start states of a region request (the trial field is an int32).
constexpr std::size_t kMaxStartStates = 1000000;

}  // namespace

std::vector<double> parse_current_axis(const std::string& text) {
    if (trim(text) == "protocol") return protocol_current_axis();
    return parse_axis(text, "current axis '" + text + "'", kMaxCurrent, "m/s");
}

std::vector<double> parse_start_axis(const std::string& text, const std::string& what, double max_abs) {
    return parse_axis(text, what + " '" + text + "'", max_abs, what.find("heading") != std::string::npos ? "deg" : "m");
}

std::size_t SweepRequest::start_state_count() const {
    if (!is_region()) return 1;
    return mul_sat(start_distances_m.size(), mul_sat(start_offsets_m.size(), start_headings_deg.size()));
}

StartPose region_start_pose(const SweepRequest& r, std::size_t start_index) {
    const std::size_t nh = r.start_headings_deg.size(), no = r.start_offsets_m.size();
    if (!r.is_region() || start_index >= r.start_state_count()) {
        throw std::out_of_range("start state " + std::to_string(start_index) + " of " +
                                std::to_string(r.is_region() ? r.start_state_count() : 0));
    }
    const double d = r.start_distances_m[start_index / (no * nh)];
    const double y = r.start_offsets_m[(start_index / nh) % no];
    const double psi = r.start_headings_deg[start_index % nh] * kPi / 180.0;
    StartPose p;
    p.heading_rad = psi;
    if (r.kind == sweep_kind::kEntranceRegion) {  // the nose at (x_e - d, y), {B} L/2 behind it
        const double half = 0.5 * run_caps::kVehicleLengthM;
        p.x_m = run_caps::kMouthPlaneXM - d - half * std::cos(psi);
        p.y_m = y - half * std::sin(psi);
    } else {
        p.x_m = -d;
        p.y_m = y;
    }
    return p;
}

void set_region_defaults(SweepRequest* r) {
    const auto axis = [](double lo, double hi, double step) {
        std::vector<double> v;
        const long n = std::lround((hi - lo) / step);
        for (long i = 0; i <= n; ++i)
            v.push_back(quantize(lo + static_cast<double>(i) * step));
        return v;
    };
    if (r->kind == sweep_kind::kEntranceRegion) {
        r->start_distances_m = {3.0};
        r->start_offsets_m = axis(-1.0, 1.0, 0.1);
        r->start_headings_deg = axis(-30.0, 30.0, 3.0);
    } else if (r->kind == sweep_kind::kRegionOfAttraction) {
        r->start_distances_m = axis(20.0, 60.0, 10.0);
        r->start_offsets_m = axis(-10.0, 10.0, 2.5);
        r->start_headings_deg = axis(-45.0, 45.0, 15.0);
    }
}

namespace {

// The region kinds' own rules: the kind, the start axes, the methods each kind runs.
void validate_kind(const SweepRequest& r) {
    const bool entrance = r.kind == sweep_kind::kEntranceRegion;
    if (!r.is_region()) {
        if (!r.start_distances_m.empty() || !r.start_offsets_m.empty() || !r.start_headings_deg.empty()) {
            throw std::invalid_argument("start axes belong to a region study (--kind entrance-region or "
                                        "region-of-attraction), not to a protocol sweep");
        }
        for (int m : r.method_ids) {
            if (m == kHoldMethodId) throw std::invalid_argument("method hold runs in an entrance-region study only");
        }
        return;
    }
    if (!entrance && r.kind != sweep_kind::kRegionOfAttraction) {
        throw std::invalid_argument("unknown kind '" + r.kind +
                                    "' (valid: protocol, entrance-region, region-of-attraction)");
    }
    const struct {
        const std::vector<double>* axis;
        const char* name;
        double lo, hi;
    } axes[] = {{&r.start_distances_m, entrance ? "start distance" : "start distances", entrance ? 0.5 : 2.5, 5000.0},
                {&r.start_offsets_m, "start offsets", -5000.0, 5000.0},
                {&r.start_headings_deg, "start headings", -180.0, 180.0}};
    for (const auto& a : axes) {
        if (a.axis->empty()) throw std::invalid_argument(std::string("empty ") + a.name + " axis");
        for (std::size_t i = 0; i < a.axis->size(); ++i) {
            const double v = (*a.axis)[i];
            if (!(std::isfinite(v) && v >= a.lo - 1e-12 && v <= a.hi + 1e-12)) {
                throw std::invalid_argument(std::string(a.name) + " value " + format_number(v) + " is not within " +
                                            format_number(a.lo) + ".." + format_number(a.hi));
            }
            if (i > 0 && !(v - (*a.axis)[i - 1] >= 1e-12)) {
                throw std::invalid_argument(std::string(a.name) + " axis is not strictly ascending at " +
                                            format_number(v));
            }
        }
    }
    if (entrance && r.start_distances_m.size() != 1) {
        throw std::invalid_argument("an entrance-region study has one start distance (got " +
                                    std::to_string(r.start_distances_m.size()) + ")");
    }
    if (r.start_state_count() > kMaxStartStates ||
        mul_sat(r.start_state_count(), static_cast<std::size_t>(std::max(r.trials, 0))) >
            static_cast<std::size_t>(std::numeric_limits<int32_t>::max())) {
        throw std::invalid_argument("the start grid has too many states (at most " + std::to_string(kMaxStartStates) +
                                    ")");
    }
    for (int m : r.method_ids) {
        if (entrance && m != kHoldMethodId) {
            throw std::invalid_argument("an entrance-region study runs method hold only (no law); got " +
                                        method_name(m));
        }
        if (!entrance && m == kHoldMethodId) {
            throw std::invalid_argument("method hold runs in an entrance-region study only");
        }
    }
    if (entrance && !r.supervisor.empty()) {
        throw std::invalid_argument("an entrance-region study runs no law for the go-around supervisor to wrap");
    }
    if (entrance && r.guidance == "pil") throw std::invalid_argument("an entrance-region study runs no law on --pil");
}

}  // namespace

void validate_request(const SweepRequest& r) {
    if (r.levels.empty()) throw std::invalid_argument("no levels requested");
    std::set<int> seen;
    for (int l : r.levels) {
        if (l < 1 || l > 3) throw std::invalid_argument("level " + std::to_string(l) + " is not 1, 2 or 3");
        if (!seen.insert(l).second) throw std::invalid_argument("level " + std::to_string(l) + " repeats");
    }
    if (r.method_ids.empty()) throw std::invalid_argument("no methods requested");
    validate_kind(r);
    seen.clear();
    for (int m : r.method_ids) {
        const std::string name = method_name(m);  // throws for a bad id
        if (!seen.insert(m).second) throw std::invalid_argument("method " + name + " repeats");
    }
    for (const auto* axis : {&r.currents_u_mps, &r.currents_v_mps}) {
        if (axis->empty()) throw std::invalid_argument("empty current grid axis");
        for (std::size_t i = 0; i < axis->size(); ++i) {
            const double v = (*axis)[i];
            if (!std::isfinite(v) || std::fabs(v) > kMaxCurrent) {
                throw std::invalid_argument("current grid value " + format_number(v) +
                                            " is not finite or beyond +-5 m/s");
            }
            if (i > 0 && !(v - (*axis)[i - 1] >= kAxisTolerance)) {
                throw std::invalid_argument("current grid axis is not strictly ascending at " + format_number(v));
            }
        }
    }
    if (r.grid_size() > kMaxGridSize) throw std::invalid_argument("current grid has more than 32767 points");
    if (r.trials < 1) throw std::invalid_argument("trials must be >= 1 (got " + std::to_string(r.trials) + ")");
    if (r.guidance != "host" && r.guidance != "pil") {
        throw std::invalid_argument("guidance must be 'host' or 'pil' (got '" + r.guidance + "')");
    }
    if (!r.supervisor.empty() && r.supervisor != kGoAroundName) {
        throw std::invalid_argument("supervisor must be 'go-around' (got '" + r.supervisor + "')");
    }
    if (r.supervisor.empty() && !r.supervisor_settings.empty()) {
        throw std::invalid_argument("go-around settings (--set go-around.NAME=VALUE) need --supervisor go-around");
    }
    if (r.run_count() > kMaxRunCount) {
        throw std::invalid_argument("the request has " +
                                    (r.run_count() == std::numeric_limits<std::size_t>::max()
                                         ? std::string("too many")
                                         : std::to_string(r.run_count())) +
                                    " runs; a sweep holds at most " + std::to_string(kMaxRunCount) +
                                    " (split it over several --out directories)");
    }
    for (const Setting& s : r.law_settings) {
        if (is_law_table(s.table_id) &&
            std::find(r.method_ids.begin(), r.method_ids.end(), s.table_id) == r.method_ids.end()) {
            throw std::invalid_argument("a law setting of method " + method_name(s.table_id) +
                                        ", which is not in the request");
        }
    }
    // The start pose and the time-limit cap, as each level's runs will see them (a region study:
    // every start state).
    if (r.is_region()) {
        for (int level : r.levels) {
            for (std::size_t i = 0; i < r.start_state_count(); ++i) {
                WorkItem w;
                w.key.level = level;
                w.key.method_id = r.method_ids.front();
                w.start = region_start_pose(r, i);
                RunSpec spec = make_run_spec(r, w);
                try {
                    check_run_spec(spec);
                } catch (const std::invalid_argument& e) {
                    throw std::invalid_argument("start state " + std::to_string(i) + " (" + format_number(w.start.x_m) +
                                                "," + format_number(w.start.y_m) + "," +
                                                format_number(w.start.heading_rad * 180.0 / kPi) + "deg) at level " +
                                                std::to_string(level) + ": " + e.what());
                }
            }
        }
        return;
    }
    for (int level : r.levels) {
        RunSpec spec;
        spec.method_id = r.method_ids.front();
        spec.level = level;
        spec.start_x_m = r.start_x_m;
        spec.start_y_m = r.start_y_m;
        spec.start_heading_rad = r.start_heading_rad;
        spec.station_estimate = r.station_estimate;
        spec.supervisor = r.supervisor;
        spec.supervisor_settings = r.supervisor_settings;
        try {
            check_run_spec(spec);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("start " + format_number(r.start_x_m) + "," + format_number(r.start_y_m) +
                                        " at level " + std::to_string(level) + ": " + e.what());
        }
    }
}

// ---- the work list --------------------------------------------------------------------------

WorkList::WorkList(const SweepRequest& request) : request_(request) {
    validate_request(request_);
    levels_desc_ = request_.levels;
    std::sort(levels_desc_.begin(), levels_desc_.end(), [](int a, int b) { return a > b; });
    starts_ = request_.start_state_count();
    per_trial_ = levels_desc_.size() * request_.method_ids.size() * request_.grid_size() * starts_;
    size_ = per_trial_ * static_cast<std::size_t>(request_.trials);
}

WorkItem WorkList::at(std::size_t n) const {
    if (n >= size_) throw std::out_of_range("work item " + std::to_string(n) + " of " + std::to_string(size_));
    const std::size_t grid = request_.grid_size();
    const std::size_t nv = request_.currents_v_mps.size();
    const std::size_t per_method = grid * starts_;
    const std::size_t per_level = request_.method_ids.size() * per_method;
    std::size_t rem = n % per_trial_;
    WorkItem w;
    const std::size_t k = n / per_trial_;
    w.key.level = levels_desc_[rem / per_level];
    rem %= per_level;
    w.key.method_id = request_.method_ids[rem / per_method];
    rem %= per_method;
    const std::size_t c = rem / starts_;
    w.key.current_index = static_cast<int>(c);
    w.current_x_mps = request_.currents_u_mps[c / nv];
    w.current_y_mps = request_.currents_v_mps[c % nv];
    if (request_.is_region()) {  // the start states of a current in index order; trial = k * S + s
        w.start_index = static_cast<long>(rem % starts_);
        w.start_trial = static_cast<int>(k);
        w.key.trial = static_cast<int>(k * starts_ + rem % starts_);
        w.start = region_start_pose(request_, rem % starts_);
    } else {
        w.key.trial = static_cast<int>(k);
        w.start = StartPose{request_.start_x_m, request_.start_y_m, request_.start_heading_rad};
    }
    return w;
}

bool WorkList::position_of(const RunKey& key, std::size_t* n) const {
    const auto li = std::find(levels_desc_.begin(), levels_desc_.end(), key.level);
    const auto mi = std::find(request_.method_ids.begin(), request_.method_ids.end(), key.method_id);
    if (li == levels_desc_.end() || mi == request_.method_ids.end() || key.current_index < 0 ||
        static_cast<std::size_t>(key.current_index) >= request_.grid_size() || key.trial < 0 ||
        static_cast<std::size_t>(key.trial) >= static_cast<std::size_t>(request_.trials) * starts_) {
        return false;
    }
    const std::size_t grid = request_.grid_size();
    const std::size_t k = static_cast<std::size_t>(key.trial) / starts_;
    const std::size_t s = static_cast<std::size_t>(key.trial) % starts_;
    *n = k * per_trial_ +
         static_cast<std::size_t>(li - levels_desc_.begin()) * request_.method_ids.size() * grid * starts_ +
         static_cast<std::size_t>(mi - request_.method_ids.begin()) * grid * starts_ +
         static_cast<std::size_t>(key.current_index) * starts_ + s;
    return true;
}

RunSpec make_run_spec(const SweepRequest& request, const WorkItem& item) {
    RunSpec s;
    s.method_id = item.key.method_id;
    s.level = item.key.level;
    s.current_x_mps = item.current_x_mps;
    s.current_y_mps = item.current_y_mps;
    s.current_index = item.key.current_index;
    s.trial = item.key.trial;
    if (request.is_region()) {  // the start state's pose, not perturbed (the grid is the sampling)
        s.start_x_m = item.start.x_m;
        s.start_y_m = item.start.y_m;
        s.start_heading_rad = item.start.heading_rad;
        s.perturb_start = false;
    } else {
        s.start_x_m = request.start_x_m;
        s.start_y_m = request.start_y_m;
        s.start_heading_rad = request.start_heading_rad;
    }
    for (const Setting& l : request.law_settings) {  // this law's rows, and every bench table's
        if (!is_law_table(l.table_id) || l.table_id == item.key.method_id) s.law_settings.push_back(l);
    }
    s.station_estimate = request.station_estimate;
    s.supervisor = request.supervisor;
    s.supervisor_settings = request.supervisor_settings;
    return s;
}

RunKey key_of(const dock::run_result_t& r) {
    RunKey k;
    k.level = r.level;
    k.method_id = r.method_id;
    k.current_index = r.current_index;
    k.trial = r.trial;
    return k;
}

}  // namespace sil
