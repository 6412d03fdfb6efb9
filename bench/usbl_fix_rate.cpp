// bench_usbl_fix_rate: the USBL's fix rate against the distance to the station along a straight
// Level 2 approach (heading 0, level, at the station's depth), on the axis and 0.5 m off it, for
// each choice of field of view, line of sight and transponder mounting point (docs/sensing.md,
// "Field of view and line of sight"). The plant is placed at each point (Plant::reset) and pinged
// with the default Tong model, its dropouts included; the line of sight is the plant's own ray cast
// (Plant::segment_clear) against the station's trimesh and the hull.
//
//   bench_usbl_fix_rate [CSV]      prints where fixes stop per choice; CSV: one row per point
//   .venv/bin/python bench/usbl_fix_rate_plot.py CSV PNG   the figure
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sil/plant/plant.hpp"
#include "sil/sensing/seed.hpp"
#include "sil/sensing/sensors.hpp"

namespace
{

constexpr double kPi = 3.14159265358979323846;
constexpr int kPings = 400; // per point: the dropout probability is 0.02-0.17 on the way

class PlantLos : public sil::LineOfSight
{
  public:
    explicit PlantLos(const sil::Plant& p) : plant_(p) {}
    bool clear(const double a[3], const double b[3]) const override { return plant_.segment_clear(a, b); }

  private:
    const sil::Plant& plant_;
};

struct Choice {
    const char* name;
    bool view;      // the documented field of view of both ends
    bool occlusion; // the line-of-sight test
    double tp[3];   // the transponder's mounting point in {D}
};

const Choice kChoices[] = {
    {"none (no view limit, no line of sight; the previous model)", false, false, {0.0, 0.0, 0.0}},
    {"view + line of sight, transponder at the {D} origin (the default)", true, true, {0.0, 0.0, 0.0}},
    {"view + line of sight, transponder at the mouth centre (-0.7, 0, 0)", true, true, {-0.7, 0.0, 0.0}},
    {"view + line of sight, transponder above the rim (-0.7, 0, -0.6)", true, true, {-0.7, 0.0, -0.6}},
};

// CG positions along the approach: every 5 m from 300 m, every 0.1 m from 20 m, every 0.01 m from
// 3 m in, to the CG at the mouth plane's x + 0.1 (the nose 0.9 m past the mouth plane).
std::vector<double> approach_xs()
{
    std::vector<double> xs;
    for (double x = -300.0; x < -20.0; x += 5.0)
        xs.push_back(x);
    for (double x = -20.0; x < -3.0; x += 0.1)
        xs.push_back(x);
    for (int i = 0; i <= 240; ++i)
        xs.push_back(-3.0 + 0.01 * i);
    return xs;
}

} // namespace

int main(int argc, char** argv)
{
    std::FILE* csv = argc > 1 ? std::fopen(argv[1], "w") : nullptr;
    if (argc > 1 && csv == nullptr) {
        std::fprintf(stderr, "bench_usbl_fix_rate: cannot write %s\n", argv[1]);
        return 3;
    }
    if (csv)
        std::fprintf(csv, "choice,offset_m,cg_x_m,nose_x_m,range_m,pings,fixes,out_of_view,occluded\n");
    sil::Plant plant;
    const PlantLos los(plant);
    const std::vector<double> xs = approach_xs();
    std::printf("USBL fix rate on a straight approach (heading 0, %d pings per point, Tong model with its dropouts; "
                "CG 0.8 m behind the nose, transceiver 0.5 m ahead of the CG and 0.16 m above the axis)\n",
                kPings);
    for (int c = 0; c < static_cast<int>(sizeof kChoices / sizeof kChoices[0]); ++c) {
        const Choice& ch = kChoices[c];
        for (const double y0 : {0.0, 0.5}) {
            sil::UsblParams p;
            if (ch.view) {
                p.min_elevation_rad = p.transponder_min_elevation_rad = -20.0 * kPi / 180.0;
                p.max_elevation_rad = p.transponder_max_elevation_rad = 90.0 * kPi / 180.0;
            } else {
                p.min_elevation_rad = p.transponder_min_elevation_rad = -0.5 * kPi;
                p.max_elevation_rad = p.transponder_max_elevation_rad = 0.5 * kPi;
            }
            p.occlusion = ch.occlusion;
            for (int i = 0; i < 3; ++i)
                p.transponder_m[i] = ch.tp[i];
            sil::UsblModel usbl(p, sil::derive_seed(2, 3, 40, c));
            double last_fix_nose = NAN, first_stop_nose = NAN;
            const char* stop_reason = "";
            for (const double x : xs) {
                plant.reset(x, y0, 0.0, 0.0, 0.0);
                const sil::SensorTruth t = sil::sensor_truth_of(0.0, plant.truth());
                const sil::UsblStats before = usbl.stats();
                int fixes = 0;
                dock::usbl_fix_t f{};
                for (int k = 0; k < kPings; ++k)
                    fixes += usbl.measure(k, t, f, &los) ? 1 : 0;
                const sil::UsblStats& after = usbl.stats();
                const double nose = x + 0.8;
                const double dx = ch.tp[0] - (x + 0.5), dy = ch.tp[1] - y0, dz = ch.tp[2] + 0.16;
                const double range = std::sqrt(dx * dx + dy * dy + dz * dz);
                const long view = static_cast<long>(after.out_of_view - before.out_of_view);
                const long occ = static_cast<long>(after.occluded - before.occluded);
                if (csv) {
                    std::fprintf(csv, "%d,%.1f,%.3f,%.3f,%.4f,%d,%d,%ld,%ld\n", c, y0, x, nose, range, kPings, fixes,
                                 view, occ);
                }
                if (fixes > 0) {
                    last_fix_nose = nose;
                } else if (std::isnan(first_stop_nose)) {
                    first_stop_nose = nose;
                    stop_reason = occ > 0 ? "line of sight" : (view > 0 ? "field of view" : "range");
                }
            }
            std::printf("  %-70s offset %.1f m: fixes stop with the nose at x = %7.3f m (%s; transceiver %.3f m "
                        "from the transponder); last fix with the nose at %7.3f m\n",
                        ch.name, y0, first_stop_nose, stop_reason,
                        std::sqrt(std::pow(ch.tp[0] - (first_stop_nose - 0.3), 2) + std::pow(ch.tp[1] - y0, 2) +
                                  std::pow(ch.tp[2] + 0.16, 2)),
                        last_fix_nose);
        }
    }
    if (csv)
        std::fclose(csv);
    return 0;
}
