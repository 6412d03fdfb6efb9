/* Consumer of an installed libdock: one step of every law through the dispatcher, from the
 * umbrella header. Exit status 0 only when every law initialises with its defaults and returns
 * DOCK_OK with a finite, wrapped heading and a finite surge reference. */
#include <libdock/libdock.h>

#include <math.h>
#include <stdio.h>

int main(void)
{
    int failures = 0;
    int m;
    /* 300 m in front of the station, 10 m to starboard, heading 0, 1 m/s over ground, a
     * 0.2 m/s cross current and a 0.1 m/s following current, docking speed 1 m/s. */
    const dock_input_t input = {-300.0f, 10.0f, 0.0f, 1.1f, 0.2f, 0.0f, 0.1f, 0.2f, 1.0f};
    for (m = (int)DOCK_METHOD_FIRST; m <= (int)DOCK_METHOD_LAST; m++) {
        dock_law_params_t params;
        dock_law_state_t state;
        dock_output_t out = {0.0f, 0.0f, 0, 0u};
        const char *name = "?";
        dock_status_t st_name = dock_method_name((dock_method_t)m, &name);
        dock_status_t st_def = dock_law_default_params((dock_method_t)m, 0.1f, &params);
        dock_status_t st_init = (st_def == DOCK_OK) ? dock_law_init(&state, &params) : st_def;
        dock_status_t st_step = (st_init == DOCK_OK) ? dock_law_step(&state, &params, &input, &out) : st_init;
        int ok = (st_name == DOCK_OK) && (st_step == DOCK_OK) && isfinite(out.heading_ref_rad) &&
                 isfinite(out.surge_ref_mps) && (fabsf(out.heading_ref_rad) <= DOCK_PI_F);
        printf("%-13s status name/default/init/step %d/%d/%d/%d  heading_ref %.4f rad  surge_ref %.3f m/s"
               "  mode %d  flags 0x%02x  %s\n",
               name, (int)st_name, (int)st_def, (int)st_init, (int)st_step, (double)out.heading_ref_rad,
               (double)out.surge_ref_mps, (int)out.mode, (unsigned)out.flags, ok ? "ok" : "FAIL");
        if (!ok) {
            failures++;
        }
    }
    printf("libdock_consumer: %d of %d laws failed\n", failures, DOCK_METHOD_COUNT);
    return (failures == 0) ? 0 : 1;
}
