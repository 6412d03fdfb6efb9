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

std::vector<double> parse_current_axis(const std::string& text) {
    const std::string t = trim(text);
    const std::string what = "current axis '" + text + "'";
    if (t == "protocol") return protocol_current_axis();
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
        if (std::fabs(values[i]) > kMaxCurrent) {
            throw std::invalid_argument(what + ": " + format_number(values[i]) + " m/s is beyond +-5 m/s");
        }
        if (i > 0 && values[i] - values[i - 1] < kAxisTolerance) {
            throw std::invalid_argument(what + ": value " + format_number(values[i]) + " repeats");
        }
    }
    return values;
}

void validate_request(const SweepRequest& r) {
    if (r.levels.empty()) throw std::invalid_argument("no levels requested");
    std::set<int> seen;
    for (int l : r.levels) {
        if (l < 1 || l > 3) throw std::invalid_argument("level " + std::to_string(l) + " is not 1, 2 or 3");
        if (!seen.insert(l).second) throw std::invalid_argument("level " + std::to_string(l) + " repeats");
    }
    if (r.method_ids.empty()) throw std::invalid_argument("no methods requested");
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
    // The start pose and the time-limit cap, as each level's runs will see them.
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
    per_trial_ = levels_desc_.size() * request_.method_ids.size() * request_.grid_size();
    size_ = per_trial_ * static_cast<std::size_t>(request_.trials);
}

WorkItem WorkList::at(std::size_t n) const {
    if (n >= size_) throw std::out_of_range("work item " + std::to_string(n) + " of " + std::to_string(size_));
    const std::size_t grid = request_.grid_size();
    const std::size_t nv = request_.currents_v_mps.size();
    const std::size_t per_level = request_.method_ids.size() * grid;
    std::size_t rem = n % per_trial_;
    WorkItem w;
    w.key.trial = static_cast<int>(n / per_trial_);
    w.key.level = levels_desc_[rem / per_level];
    rem %= per_level;
    w.key.method_id = request_.method_ids[rem / grid];
    rem %= grid;
    w.key.current_index = static_cast<int>(rem);
    w.current_x_mps = request_.currents_u_mps[rem / nv];
    w.current_y_mps = request_.currents_v_mps[rem % nv];
    return w;
}

bool WorkList::position_of(const RunKey& key, std::size_t* n) const {
    const auto li = std::find(levels_desc_.begin(), levels_desc_.end(), key.level);
    const auto mi = std::find(request_.method_ids.begin(), request_.method_ids.end(), key.method_id);
    if (li == levels_desc_.end() || mi == request_.method_ids.end() || key.current_index < 0 ||
        static_cast<std::size_t>(key.current_index) >= request_.grid_size() || key.trial < 0 ||
        key.trial >= request_.trials) {
        return false;
    }
    const std::size_t grid = request_.grid_size();
    *n = static_cast<std::size_t>(key.trial) * per_trial_ +
         static_cast<std::size_t>(li - levels_desc_.begin()) * request_.method_ids.size() * grid +
         static_cast<std::size_t>(mi - request_.method_ids.begin()) * grid +
         static_cast<std::size_t>(key.current_index);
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
    s.start_x_m = request.start_x_m;
    s.start_y_m = request.start_y_m;
    s.start_heading_rad = request.start_heading_rad;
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
