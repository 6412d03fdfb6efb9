// The results log's reader and writer: see sil/sweep/results_log.hpp.
#include "sil/sweep/results_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "sil/base/angle.hpp"
#include "sil/base/text.hpp"
#include "sil/run/outcome.hpp"
#include "sil/run/run.hpp"
#include "sil/run/run_spec_check.hpp"
#include "sil/sweep/sweep_dir.hpp"
#include "sil/vehicle/law_settings.hpp"
#include "sil/vehicle/methods.hpp"

namespace sil {

const char* const kResultsChannel = "RUN_RESULT";

namespace {

using namespace results_log;

// LCM fingerprints of the schema 1 and schema 2 layouts of dock.run_result_t
// (lcmtypes/run_result_t.lcm before schema 2 and 3), recognised so that an old results log is
// refused by name instead of as damage.
constexpr std::uint64_t kRunResultSchema1Hash = 0xc697ed15ddaaae2dULL;
constexpr std::uint64_t kRunResultSchema2Hash = 0xe2918e204d352c46ULL;
constexpr int kMaxAttempts = 9;              // DOCK_GO_AROUND_MAX_ATTEMPTS (libdock/go_around.h)
constexpr double kCurrentTolerance = 1e-9;   // [m/s], as the grid's rounding
constexpr double kStartTolerance = 1e-9;     // [m]
constexpr double kHeadingTolerance = 1e-12;  // [rad]
constexpr double kLevel1PositionM = 0.5;     // Level 1 start perturbation, x and y (sil::start_perturbation)
constexpr double kLevel1HeadingRad = 1.0 * kPi / 180.0;

std::uint64_t be(const unsigned char* p, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i)
        v = (v << 8) | p[i];
    return v;
}

void put_be(std::vector<unsigned char>* out, std::uint64_t v, int n) {
    for (int i = n - 1; i >= 0; --i)
        out->push_back(static_cast<unsigned char>(v >> (8 * i)));
}

// The position of the next sync word at or after `from`, or size.
std::size_t next_sync(const unsigned char* d, std::size_t size, std::size_t from) {
    const unsigned char s[4] = {0xED, 0xA1, 0xDA, 0x01};
    for (std::size_t i = from; i + 4 <= size; ++i) {
        if (d[i] == s[0] && std::memcmp(d + i, s, 4) == 0) return i;
    }
    return size;
}

bool all_zero(std::initializer_list<double> v) {
    for (double x : v) {
        if (x != 0.0) return false;
    }
    return true;
}

}  // namespace

std::string check_result_fields(const dock::run_result_t& r) {
    if (r.schema_version != kRunResultSchemaVersion) {
        return "schema_version " + std::to_string(r.schema_version) + " is not " +
               std::to_string(kRunResultSchemaVersion);
    }
    if (r.level < 1 || r.level > 3) return "level " + std::to_string(r.level) + " is not 1, 2 or 3";
    std::string name;
    try {
        name = method_name(r.method_id);
    } catch (const std::invalid_argument&) {
        return "method id " + std::to_string(r.method_id) + " is not 1..7";
    }
    if (r.method != name)
        return "method name '" + printable(r.method) + "' is not that of method id " + std::to_string(r.method_id);
    Outcome outcome{};
    if (!outcome_from_code(r.outcome, &outcome))
        return "outcome code " + std::to_string(r.outcome) + " is not " + outcome_code_range();
    if (r.outcome_name != outcome_name(outcome)) {
        return "outcome name '" + printable(r.outcome_name) + "' is not that of outcome code " +
               std::to_string(r.outcome);
    }
    if ((r.mouth_crossed != 0 && r.mouth_crossed != 1) || (r.throat_crossed != 0 && r.throat_crossed != 1)) {
        return "crossing flags must be 0 or 1 (mouth " + std::to_string(r.mouth_crossed) + ", throat " +
               std::to_string(r.throat_crossed) + ")";
    }
    if (outcome == Outcome::Docked && !(r.mouth_crossed && r.throat_crossed))
        return "a docked run that did not cross both sections";
    if (r.throat_crossed && !r.mouth_crossed) return "throat crossed without the mouth";
    const double doubles[] = {r.current_x_mps,
                              r.current_y_mps,
                              r.dock_speed_mps,
                              r.start_x_m,
                              r.start_y_m,
                              r.start_heading_rad,
                              r.mouth_time_s,
                              r.mouth_nose_x_m,
                              r.mouth_nose_y_m,
                              r.mouth_nose_z_m,
                              r.mouth_cg_x_m,
                              r.mouth_cg_y_m,
                              r.mouth_heading_rad,
                              r.mouth_course_rad,
                              r.mouth_crab_rad,
                              r.mouth_speed_mps,
                              r.throat_time_s,
                              r.throat_nose_x_m,
                              r.throat_nose_y_m,
                              r.throat_nose_z_m,
                              r.throat_cg_x_m,
                              r.throat_cg_y_m,
                              r.throat_heading_rad,
                              r.throat_course_rad,
                              r.throat_crab_rad,
                              r.throat_speed_mps,
                              r.vehicle_mass_kg,
                              r.thruster_impulse_ns,
                              r.peak_contact_force_n,
                              r.thruster_effort_ns,
                              r.final_x_m,
                              r.final_y_m,
                              r.final_heading_rad,
                              r.time_limit_s,
                              r.sim_time_s,
                              r.wall_time_s};
    for (double v : doubles) {
        if (!std::isfinite(v)) return "a value that is not finite";
    }
    if (!r.mouth_crossed &&
        !all_zero({r.mouth_time_s, r.mouth_nose_x_m, r.mouth_nose_y_m, r.mouth_nose_z_m, r.mouth_cg_x_m, r.mouth_cg_y_m,
                   r.mouth_heading_rad, r.mouth_course_rad, r.mouth_crab_rad, r.mouth_speed_mps})) {
        return "mouth not crossed but mouth section values set";
    }
    if (!r.throat_crossed && !all_zero({r.throat_time_s, r.throat_nose_x_m, r.throat_nose_y_m, r.throat_nose_z_m,
                                        r.throat_cg_x_m, r.throat_cg_y_m, r.throat_heading_rad, r.throat_course_rad,
                                        r.throat_crab_rad, r.throat_speed_mps})) {
        return "throat not crossed but throat section values set";
    }
    if (r.trial < 0) return "trial " + std::to_string(r.trial) + " is negative";
    if (r.current_index < -1) return "current index " + std::to_string(r.current_index) + " is below -1";
    if (r.contact_steps < 0) return "contact steps " + std::to_string(r.contact_steps) + " is negative";
    if (r.thruster_effort_ns < 0.0) return "negative thruster effort";
    if (r.attempts < 1 || r.attempts > kMaxAttempts) {
        return "attempts " + std::to_string(r.attempts) + " is not 1.." + std::to_string(kMaxAttempts);
    }
    if (std::fabs(r.current_x_mps) > 5.0 || std::fabs(r.current_y_mps) > 5.0) return "current beyond +-5 m/s";
    if (std::fabs(r.start_x_m) > run_caps::kMaxStartDistanceM + kLevel1PositionM ||
        std::fabs(r.start_y_m) > run_caps::kMaxStartDistanceM + kLevel1PositionM) {
        return "start beyond 5 km";
    }
    if (!(r.dock_speed_mps > 0.0 && r.dock_speed_mps <= run_caps::kMaxDockSpeedMps))
        return "u_dock not in (0, 1.5] m/s";
    if (!(r.time_limit_s > 0.0 && r.time_limit_s <= run_caps::kMaxSimTimeS)) return "time limit not in (0, 36000] s";
    if (r.sim_time_s < 0.0) return "negative sim time";
    if (!(r.vehicle_mass_kg > 0.0)) return "vehicle mass not > 0";
    if (r.wall_time_s < 0.0) return "negative wall time";
    if (r.station_estimate != "truth" && r.station_estimate != "fixes" && r.station_estimate != "fixes-gated" &&
        r.station_estimate != "filtered") {
        return "station estimate '" + printable(r.station_estimate) + "' is not truth, fixes, fixes-gated or filtered";
    }
    if ((r.level == 1) != (r.station_estimate == "truth")) {
        return "station estimate '" + printable(r.station_estimate) + "' at level " + std::to_string(r.level) +
               " (truth at level 1 only)";
    }
    return "";
}

std::string check_result_against(const dock::run_result_t& r, const WorkList& work, std::size_t* position) {
    const RunKey key = key_of(r);
    if (!work.position_of(key, position)) return "run " + to_string(key) + " is not part of this sweep";
    const WorkItem w = work.at(*position);
    if (!(std::fabs(w.current_x_mps - r.current_x_mps) <= kCurrentTolerance &&
          std::fabs(w.current_y_mps - r.current_y_mps) <= kCurrentTolerance)) {
        return "run " + to_string(key) + " has current " + format_number(r.current_x_mps) + "," +
               format_number(r.current_y_mps) + ", not the grid's " + format_number(w.current_x_mps) + "," +
               format_number(w.current_y_mps);
    }
    const SweepRequest& q = work.request();
    const bool l1 = r.level == 1;
    const double dp = l1 ? kLevel1PositionM + kStartTolerance : kStartTolerance;
    const double dh = l1 ? kLevel1HeadingRad + kHeadingTolerance : kHeadingTolerance;
    if (!(std::fabs(r.start_x_m - q.start_x_m) <= dp && std::fabs(r.start_y_m - q.start_y_m) <= dp &&
          std::fabs(wrap_pi(r.start_heading_rad - q.start_heading_rad)) <= dh)) {
        return "run " + to_string(key) + " started at " + format_number(r.start_x_m) + "," +
               format_number(r.start_y_m) + ", not at the manifest's start";
    }
    const std::string estimate = l1 ? std::string("truth") : q.station_estimate;
    if (r.station_estimate != estimate) {
        return "run " + to_string(key) + " has station estimate '" + printable(r.station_estimate) +
               "', the manifest '" + estimate + "'";
    }
    const int most = q.supervisor.empty() ? 1 : supervisor_plan(q.supervisor_settings).max_attempts;
    if (r.attempts > most) {
        return "run " + to_string(key) + " made " + std::to_string(r.attempts) + " attempts, the manifest allows " +
               std::to_string(most);
    }
    const std::string settings = law_settings_text(make_run_spec(q, w).law_settings);
    if (r.law_settings != settings) {
        return "run " + to_string(key) + " has law settings '" + printable(r.law_settings) + "', the manifest '" +
               settings + "'";
    }
    return "";
}

ResultsLogScan scan_results(const unsigned char* d, std::size_t size, const std::string& name, const WorkList* work,
                            const ResultVisitor& visit) {
    ResultsLogScan scan;
    scan.file_bytes = static_cast<std::int64_t>(size);
    std::size_t pos = 0;
    while (pos < size) {
        std::string problem;
        bool torn = false;
        std::size_t total = 0;
        const unsigned char* h = d + pos;
        const std::size_t left = size - pos;
        if (left < kHeaderBytes) {
            const unsigned char sync[4] = {0xED, 0xA1, 0xDA, 0x01};
            torn = next_sync(d, size, pos + 1) == size && std::memcmp(h, sync, std::min<std::size_t>(left, 4)) == 0;
            problem = "torn event header (" + std::to_string(left) + " of " + std::to_string(kHeaderBytes) + " bytes)";
        } else if (be(h, 4) != kSyncWord) {
            problem = "bad sync word";
        } else {
            const auto chan_len = static_cast<std::int32_t>(be(h + 20, 4));
            const auto data_len = static_cast<std::int32_t>(be(h + 24, 4));
            if (chan_len <= 0 || chan_len > kMaxChannelBytes || data_len < 0 || data_len > kMaxDataBytes) {
                problem = "implausible event lengths (channel " + std::to_string(chan_len) + ", data " +
                          std::to_string(data_len) + ")";
            } else {
                total = kHeaderBytes + static_cast<std::size_t>(chan_len) + static_cast<std::size_t>(data_len);
                const unsigned char* payload = h + kHeaderBytes + chan_len;
                const std::string channel(
                    reinterpret_cast<const char*>(h + kHeaderBytes),
                    std::min<std::size_t>(static_cast<std::size_t>(chan_len), left - kHeaderBytes));
                if (left < total) {
                    torn = next_sync(d, size, pos + 1) == size &&
                           std::string(kResultsChannel).compare(0, channel.size(), channel) == 0;
                    problem = "torn event (" + std::to_string(left) + " of " + std::to_string(total) + " bytes)";
                } else if (channel != kResultsChannel) {
                    problem = "event on channel '" + printable(channel) + "', not " + kResultsChannel;
                } else if (data_len >= 8 && be(payload, 8) == kRunResultSchema1Hash) {
                    throw std::runtime_error(name +
                                             ": a schema 1 results log (written by an older dock-sweep, before the "
                                             "entrance recorded the vehicle's {B} pose); this build reads schema 3: "
                                             "use another --out directory (the file is left as it is)");
                } else if (data_len >= 8 && be(payload, 8) == kRunResultSchema2Hash) {
                    throw std::runtime_error(name +
                                             ": a schema 2 results log (written by an older dock-sweep, before the "
                                             "run result recorded its attempts and thruster effort); this build reads "
                                             "schema 3: use another --out directory (the file is left as it is)");
                } else {
                    dock::run_result_t r;
                    int used = -1;
                    try {  // the generated decoder throws on some damaged string lengths (0: assign(p, -1))
                        used = r.decode(payload, 0, data_len);
                    } catch (const std::exception&) {
                        used = -1;
                    }
                    if (used != data_len) {
                        problem = "event does not decode as dock.run_result_t";
                    } else {
                        problem = check_result_fields(r);
                        std::size_t position = 0;
                        if (problem.empty() && work != nullptr) problem = check_result_against(r, *work, &position);
                        if (problem.empty()) {
                            if (pos == 0) scan.first_event_valid = true;
                            ++scan.valid_events;
                            if (visit)
                                visit(r, position, static_cast<std::int64_t>(pos), static_cast<std::int64_t>(total));
                            pos += total;
                            continue;
                        }
                    }
                }
            }
        }
        // An invalid event: the damaged range runs to the next sync word (or the end).
        const std::size_t next = next_sync(d, size, pos + 1);
        DamagedRange range;
        range.offset = static_cast<std::int64_t>(pos);
        range.bytes = static_cast<std::int64_t>(next - pos);
        range.reason = problem;
        if (pos == 0) {
            scan.first_event_problem = problem;
            scan.torn_only = torn;
        }
        scan.damaged.push_back(range);
        pos = next;
    }
    return scan;
}

ResultsLogScan scan_results_file(const std::string& path, const WorkList* work, const ResultVisitor& visit) {
    if (check_plain_file(path) == PathKind::Missing) return ResultsLogScan{};
    const MappedFile file(path);
    const std::string name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
    return scan_results(file.data(), file.size(), name, work, visit);
}

std::vector<unsigned char> encode_result_event(const dock::run_result_t& r, std::int64_t event_number) {
    const int size = r.getEncodedSize();
    const std::string channel = kResultsChannel;
    std::vector<unsigned char> out;
    out.reserve(kHeaderBytes + channel.size() + static_cast<std::size_t>(size));
    put_be(&out, kSyncWord, 4);
    put_be(&out, static_cast<std::uint64_t>(event_number), 8);
    put_be(&out, static_cast<std::uint64_t>(event_number), 8);  // timestamp: completion sequence number
    put_be(&out, channel.size(), 4);
    put_be(&out, static_cast<std::uint64_t>(size), 4);
    out.insert(out.end(), channel.begin(), channel.end());
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(size));
    if (r.encode(out.data() + at, 0, size) != size) throw std::runtime_error("cannot encode a run_result_t");
    return out;
}

ResultsWriter::ResultsWriter(int fd, const std::string& path, std::int64_t existing_events)
    : fd_(fd), path_(path), next_(existing_events) {}

ResultsWriter::~ResultsWriter() {
    if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::write(const dock::run_result_t& r) {
    const std::vector<unsigned char> ev = encode_result_event(r, next_);
    pending_.insert(pending_.end(), ev.begin(), ev.end());
    ++next_;
    ++pending_events_;
}

void ResultsWriter::sync() {
    struct stat st {};
    if (::fstat(fd_, &st) != 0) throw std::runtime_error(path_ + ": cannot stat: " + std::strerror(errno));
    const off_t start = st.st_size;  // O_APPEND: the batch goes here
    std::size_t done = 0;
    while (done < pending_.size()) {
        const ssize_t k = ::write(fd_, pending_.data() + done, pending_.size() - done);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) {
            const std::string why = k < 0 ? std::strerror(errno) : "nothing written";
            // Our own partly written batch: cut it at once, so that no torn event of ours stays.
            const bool cut = ::ftruncate(fd_, start) == 0 && ::fsync(fd_) == 0;
            const std::size_t events = static_cast<std::size_t>(pending_events_);
            next_ -= pending_events_;
            pending_events_ = 0;
            pending_.clear();
            throw std::runtime_error(path_ + ": write error: " + why + " (" + std::to_string(events) +
                                     " results not written; " +
                                     (cut ? "the " + std::to_string(done) +
                                                " bytes of them already written were cut, "
                                                "the log ends at its last whole event"
                                          : "the partly written bytes could not be cut: the next run cuts them") +
                                     ")");
        }
        done += static_cast<std::size_t>(k);
    }
    pending_.clear();
    pending_events_ = 0;
    if (::fsync(fd_) != 0) throw std::runtime_error(path_ + ": fsync error: " + std::strerror(errno));
}

}  // namespace sil
