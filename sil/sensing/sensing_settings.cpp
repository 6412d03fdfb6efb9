// The sensing parameters as settings tables: see sil/sensing/sensing_settings.hpp. Every row's
// source is the one docs/parameters.md gives ([S] Stonefish docs, [SR] Stonefish's realistic USBL
// and its documented example, [E] EvoLogics' accuracy figure, [T] Tong et al. 2019, [N] team notes
// on the DVL, [X] an AHRS's stated accuracy).
#include "sil/sensing/sensing_settings.hpp"

#include <stdexcept>
#include <string>

namespace sil {

namespace {

using Getter = double (*)(const SensingConfig&);
using Setter = void (*)(SensingConfig&, double);

struct RowDef {
    int table;
    const char* name;
    const char* unit;
    std::vector<std::string> choices;  // empty: a real row
    double lo, hi;
    Getter get;
    Setter set;
    const char* source;
};

constexpr double kHalfPi = 0.5 * kPi;

// A real field of SensingConfig, and a choice field (an int, or a bool as off/on).
#define REAL(table, name, unit, lo, hi, field, source)                                                                 \
    RowDef {                                                                                                           \
        table, name, unit, {}, lo, hi, [](const SensingConfig& c) { return static_cast<double>(c.field); },            \
            [](SensingConfig& c, double v) { c.field = v; }, source                                                    \
    }
#define CHOICE(table, name, names, field, source)                                                                      \
    RowDef {                                                                                                           \
        table, name, "1", names, 0.0, 0.0, [](const SensingConfig& c) { return static_cast<double>(c.field); },        \
            [](SensingConfig& c, double v) { c.field = static_cast<int>(v); }, source                                  \
    }
#define ONOFF(table, name, field, source)                                                                              \
    RowDef {                                                                                                           \
        table, name, "1", {"off", "on"}, 0.0, 1.0, [](const SensingConfig& c) { return c.field ? 1.0 : 0.0; },         \
            [](SensingConfig& c, double v) { c.field = v != 0.0; }, source                                             \
    }

const std::vector<RowDef>& row_defs() {
    using namespace sensing_table;
    static const std::vector<RowDef> rows = {
        // ---- usbl
        CHOICE(kUsbl, "model", (std::vector<std::string>{"tong", "stonefish"}), sensors.usbl.model,
               "tong: Tong et al. 2019 [T] per array axis, our derivation (default); stonefish: the survey's "
               "simulator, Stonefish's USBLReal.cpp as its code computes it [SR] (docs/sensing.md)"),
        REAL(kUsbl, "carrier_hz", "Hz", 1000.0, 1.0e6, sensors.usbl.carrier_hz,
             "[E] the centre of the EvoLogics 18/34's 18-34 kHz band"),
        REAL(kUsbl, "baseline_m", "m", 1.0e-3, 10.0, sensors.usbl.baseline_m,
             "assumption: half a wavelength at the carrier, an unambiguous pair (no array drawing is public)"),
        REAL(kUsbl, "tof_sigma_s", "s", 0.0, 1.0e-2, sensors.usbl.tof_sigma_s,
             "[SR] the documented example's time_of_flight (two-way); a range sigma c sigma_t / 2"),
        REAL(kUsbl, "phase_sigma_rad", "rad", 0.0, kPi, sensors.usbl.phase_sigma_rad,
             "derived from [E]: the phase term alone gives a horizontal Drms of 0.1 % of the slant range"),
        REAL(kUsbl, "baseline_error_m", "m", -0.1, 0.1, sensors.usbl.baseline_error_m,
             "assumption: a calibrated array ([SR]'s example: 1e-4 m on 0.05 m)"),
        REAL(kUsbl, "sound_speed_mps", "m/s", 1300.0, 1700.0, sensors.usbl.sound_speed_mps,
             "nominal sea water, the true speed in the simulation (latency 2 R / c)"),
        REAL(kUsbl, "sound_speed_sigma_mps", "m/s", 0.0, 75.0, sensors.usbl.sound_speed_sigma_mps,
             "assumption: one draw per run, 1 deg C of temperature uncertainty (about 3 m/s)"),
        REAL(kUsbl, "depth_sigma_m", "m", 0.0, 10.0, sensors.usbl.depth_sigma_m,
             "assumption: the depth sensor's figure, at each end, for the vertical coordinate ([SR])"),
        REAL(kUsbl, "lever_arm_x_m", "m", -10.0, 10.0, sensors.usbl.lever_arm_m[0],
             "assumption: on the front payload section, 0.5 m ahead of the CG (no public scenario places it)"),
        REAL(kUsbl, "lever_arm_y_m", "m", -10.0, 10.0, sensors.usbl.lever_arm_m[1], "assumption: on the axis"),
        REAL(kUsbl, "lever_arm_z_m", "m", -10.0, 10.0, sensors.usbl.lever_arm_m[2],
             "assumption: 0.16 m above the axis, the head above the 0.115 m hull radius"),
        REAL(kUsbl, "transponder_x_m", "m", -100.0, 100.0, sensors.usbl.transponder_m[0],
             "assumption: the {D} origin, the station centre inside the tube (docs/sensing.md, its consequence)"),
        REAL(kUsbl, "transponder_y_m", "m", -100.0, 100.0, sensors.usbl.transponder_m[1], "assumption: as x"),
        REAL(kUsbl, "transponder_z_m", "m", -100.0, 100.0, sensors.usbl.transponder_m[2], "assumption: as x"),
        REAL(kUsbl, "min_elevation_rad", "rad", -kHalfPi, kHalfPi, sensors.usbl.min_elevation_rad,
             "[SR]'s documented field of view (min_vertical_fov 0, max_vertical_fov 220 deg about the device's "
             "up axis: the transponder at least 20 deg below the transceiver's horizontal), the device's axes "
             "taken as the body's"),
        REAL(kUsbl, "max_elevation_rad", "rad", -kHalfPi, kHalfPi, sensors.usbl.max_elevation_rad,
             "[SR]'s documented field of view: no upper limit (its cone includes the up axis)"),
        REAL(kUsbl, "transponder_min_elevation_rad", "rad", -kHalfPi, kHalfPi,
             sensors.usbl.transponder_min_elevation_rad,
             "assumption: the transponder has the same documented field of view, its axes those of {D}"),
        REAL(kUsbl, "transponder_max_elevation_rad", "rad", -kHalfPi, kHalfPi,
             sensors.usbl.transponder_max_elevation_rad, "assumption: as the lower limit"),
        ONOFF(kUsbl, "occlusion", sensors.usbl.occlusion,
              "[SR] (AcousticModem.cpp): a ray test between the ends against the static bodies and the robots, "
              "on by default; here against the station's trimesh and the hull"),
        REAL(kUsbl, "min_range_m", "m", 0.0, 1.0e4, sensors.usbl.min_range_m,
             "assumption: no usable phase geometry inside the station mouth"),
        REAL(kUsbl, "max_range_m", "m", 1.0, 1.0e5, sensors.usbl.max_range_m,
             "[SR] the documented example's operating range"),
        REAL(kUsbl, "dropout_prob_base", "1", 0.0, 1.0, sensors.usbl.dropout_prob_base,
             "assumption (Tong model; Stonefish's has no random dropouts)"),
        REAL(kUsbl, "dropout_prob_per_m", "1/m", 0.0, 1.0, sensors.usbl.dropout_prob_per_m,
             "assumption: losses grow with range, 0.17 at 300 m (Tong model)"),
        REAL(kUsbl, "outlier_prob", "1", 0.0, 1.0, sensors.usbl.outlier_prob,
             "[SR] has no outliers; ours kept as a parameter, off (Tong model)"),
        REAL(kUsbl, "outlier_range_min_m", "m", 0.0, 1.0e4, sensors.usbl.outlier_range_min_m, "assumption"),
        REAL(kUsbl, "outlier_range_max_m", "m", 0.0, 1.0e4, sensors.usbl.outlier_range_max_m, "assumption"),
        REAL(kUsbl, "outlier_bearing_min_rad", "rad", 0.0, kPi, sensors.usbl.outlier_bearing_min_rad, "assumption"),
        REAL(kUsbl, "outlier_bearing_max_rad", "rad", 0.0, kPi, sensors.usbl.outlier_bearing_max_rad, "assumption"),
        REAL(kUsbl, "sf_carrier_hz", "Hz", 1000.0, 1.0e6, sensors.usbl.stonefish.carrier_hz,
             "[SR] documented example: frequency 25000"),
        REAL(kUsbl, "sf_baseline_m", "m", 1.0e-3, 10.0, sensors.usbl.stonefish.baseline_m,
             "[SR] documented example: baseline 0.05"),
        REAL(kUsbl, "sf_tof_sigma", "1", 0.0, 10.0, sensors.usbl.stonefish.tof_sigma,
             "[SR] documented example: time_of_flight 0.00001 (its header: s; its code: a fraction of the "
             "coordinate, sf_noise_units)"),
        REAL(kUsbl, "sf_sound_velocity_sigma", "1", 0.0, 100.0, sensors.usbl.stonefish.sound_velocity_sigma,
             "[SR] documented example: sound_velocity 1.0 (its header: m/s; its code: a fraction of the "
             "coordinate, so 1.0 is 100 % per fix; sf_noise_units)"),
        REAL(kUsbl, "sf_phase_sigma_rad", "rad", 0.0, kPi, sensors.usbl.stonefish.phase_sigma_rad,
             "[SR] documented example: phase 0.01"),
        REAL(kUsbl, "sf_baseline_error_m", "m", -1.0, 1.0, sensors.usbl.stonefish.baseline_error_m,
             "[SR] documented example: baseline_error 0.0001"),
        REAL(kUsbl, "sf_depth_sigma_m", "m", 0.0, 10.0, sensors.usbl.stonefish.depth_sigma_m,
             "[SR] documented example: depth 0.1"),
        CHOICE(kUsbl, "sf_noise_units", (std::vector<std::string>{"code", "header"}),
               sensors.usbl.stonefish.noise_units,
               "code (default): the time-of-flight and sound-velocity figures added as fractions, as its code "
               "does; header: in the units its header documents (s, m/s)"),
        // ---- dvl
        REAL(kDvl, "bottom_sigma_mps", "m/s", 0.0, 1.0, sensors.dvl.bottom_sigma_mps,
             "[N] Teledyne WHN 600 simulator settings, the middle of 0.0015-0.005"),
        REAL(kDvl, "water_sigma_mps", "m/s", 0.0, 1.0, sensors.dvl.water_sigma_mps, "[N]"),
        REAL(kDvl, "altitude_sigma_m", "m", 0.0, 10.0, sensors.dvl.altitude_sigma_m, "[S] DVL example"),
        REAL(kDvl, "min_altitude_m", "m", 0.0, 1.0e3, sensors.dvl.min_altitude_m, "[S] DVL example"),
        REAL(kDvl, "max_altitude_m", "m", 0.0, 1.0e4, sensors.dvl.max_altitude_m, "[S] DVL example"),
        REAL(kDvl, "seabed_depth_m", "m", -1.0e3, 1.0e4, sensors.dvl.seabed_depth_m,
             "assumption: a flat seabed 1 m below the station axis"),
        // ---- ahrs
        REAL(kAhrs, "heading_sigma_rad", "rad", 0.0, 1.0, sensors.ahrs_depth.heading_sigma_rad,
             "[S] compass example 0.1 deg, the white part"),
        REAL(kAhrs, "heading_bias_sigma_rad", "rad", 0.0, 0.2, sensors.ahrs_depth.heading_bias_sigma_rad,
             "[X] a MEMS AHRS's 1 deg heading accuracy, the part that stays over a run (one draw per run)"),
        REAL(kAhrs, "yaw_rate_sigma_radps", "rad/s", 0.0, 1.0, sensors.ahrs_depth.yaw_rate_sigma_radps, "assumption"),
        // ---- depth
        REAL(kDepth, "depth_sigma_m", "m", 0.0, 10.0, sensors.ahrs_depth.depth_sigma_m,
             "assumption: about 0.01 % of a 200 m full-scale pressure sensor"),
        // ---- navigation (its measurement figures follow the sensors: a matched filter)
        CHOICE(kNavigation, "information", (std::vector<std::string>{"estimate", "truth"}), information,
               "estimate (default): the sensors through the navigation; truth: the plant's truth as at Level 1, "
               "at the level's docking speed (the sensitivity study's reference)"),
        REAL(kNavigation, "reference_x_m", "m", -10.0, 10.0, navigation.reference_x_m,
             "the laws' reference point, body x from the CG (0: the CG, {B}'s origin; 0.8: the nose)"),
        REAL(kNavigation, "prior_sigma_m", "m", 1.0e-6, 1.0e4, prior_sigma_m,
             "assumption: a GPS fix at the surface before the dive (survey IV-A1)"),
        REAL(kNavigation, "position_random_walk_m2ps", "m^2/s", 0.0, 100.0, navigation.position_random_walk_m2ps,
             "assumption (tuning)"),
        REAL(kNavigation, "scale_drift_time_s", "s", 0.0, 1.0e4, navigation.scale_drift_time_s, "assumption (tuning)"),
        REAL(kNavigation, "current_random_walk_m2ps3", "m^2/s^3", 0.0, 1.0, navigation.current_random_walk_m2ps3,
             "assumption: a current constant over a run"),
        REAL(kNavigation, "current_prior_sigma_mps", "m/s", 1.0e-6, 10.0, navigation.current_prior_sigma_mps,
             "covers the study's current grid"),
        REAL(kNavigation, "gate_probability", "1", 0.5, 0.999999, navigation.gate_probability,
             "the chi-square gate of the filter and of fixes-gated"),
        REAL(kNavigation, "velocity_timeout_s", "s", 1.0e-3, 100.0, navigation.velocity_timeout_s,
             "a DVL track older than this is not used"),
        REAL(kNavigation, "velocity_lost_sigma_mps", "m/s", 0.0, 10.0, navigation.velocity_lost_sigma_mps,
             "assumption"),
        REAL(kNavigation, "history_max_age_s", "s", 0.1, 10.0, navigation.history_max_age_s,
             "fixes measured longer ago are stale"),
    };
    return rows;
}

#undef REAL
#undef CHOICE
#undef ONOFF

const char* table_name(int id) {
    using namespace sensing_table;
    switch (id) {
    case kUsbl: return "usbl";
    case kDvl: return "dvl";
    case kAhrs: return "ahrs";
    case kDepth: return "depth";
    default: return "navigation";
    }
}

const char* table_what(int id) {
    using namespace sensing_table;
    switch (id) {
    case kUsbl: return "the inverted USBL, both models (docs/sensing.md)";
    case kDvl: return "the DVL";
    case kAhrs: return "the AHRS heading and yaw rate";
    case kDepth: return "the depth sensor";
    default: return "the navigation filter (its measurement figures follow the sensors' tables)";
    }
}

// The rows of one table, in order, with their indices into row_defs().
std::vector<std::size_t> rows_of(int table) {
    std::vector<std::size_t> out;
    const std::vector<RowDef>& defs = row_defs();
    for (std::size_t i = 0; i < defs.size(); ++i) {
        if (defs[i].table == table) out.push_back(i);
    }
    return out;
}

// The defaults with one table's values set; the navigation's measurement figures are matched to
// the sensors before its own rows are set.
void apply(SensingConfig& c, int table, const SettingValues& values) {
    const std::vector<std::size_t> rows = rows_of(table);
    for (const auto& [index, value] : values) {
        if (index >= rows.size())
            throw std::invalid_argument(std::string(table_name(table)) + ": row out of the table");
        row_defs()[rows[index]].set(c, value);
    }
}

SensingConfig config_of(const std::vector<Setting>& settings) {
    using namespace sensing_table;
    SensingConfig c;
    for (int t : {kUsbl, kDvl, kAhrs, kDepth}) {
        apply(c, t, values_of(settings, t));
    }
    validate_sensor_params(c.sensors);
    c.navigation = default_navigation_params(c.sensors);
    apply(c, kNavigation, values_of(settings, kNavigation));
    validate_navigation_params(c.navigation);
    if (!(c.prior_sigma_m > 0.0)) throw std::invalid_argument("navigation.prior_sigma_m must be > 0");
    return c;
}

}  // namespace

std::vector<SettingTable> sensing_setting_tables() {
    using namespace sensing_table;
    const SensingConfig defaults;
    std::vector<SettingTable> out;
    for (int id : {kUsbl, kDvl, kAhrs, kDepth, kNavigation}) {
        SettingTable t;
        t.id = id;
        t.name = table_name(id);
        t.what = table_what(id);
        for (const std::size_t i : rows_of(id)) {
            const RowDef& d = row_defs()[i];
            SettingRow r;
            r.name = d.name;
            r.unit = d.unit;
            r.choice = !d.choices.empty();
            r.choices = d.choices;
            r.min_value = r.choice ? 0.0 : d.lo;
            r.max_value = r.choice ? static_cast<double>(d.choices.size() - 1) : d.hi;
            r.default_value = d.get(defaults);
            r.source = d.source;
            t.rows.push_back(r);
        }
        t.check = [id](const SettingValues& values) {
            std::vector<Setting> s;
            for (const auto& [index, value] : values)
                s.push_back(Setting{id, index, value});
            try {
                (void)config_of(s);
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(std::string("the settings of ") + table_name(id) + ": " + e.what());
            }
        };
        out.push_back(std::move(t));
    }
    return out;
}

SensingConfig sensing_config(const std::vector<Setting>& settings) { return config_of(settings); }

}  // namespace sil
