/* Bare-metal link check for the Cortex-M4F libdock.a (cross_compile.sh): one step of every law
 * through the dispatcher, linked against newlib's libm with the no-OS stubs (nosys.specs). The
 * result is kept in a volatile so that nothing is optimised away; the image is never run. */
#include "libdock/dock_law.h"

volatile float g_heading_sum;
volatile int g_status_sum;

int main(void)
{
    const dock_input_t input = {-300.0f, 10.0f, 0.0f, 1.1f, 0.2f, 0.0f, 0.1f, 0.2f, 1.0f};
    int m;
    for (m = (int)DOCK_METHOD_FIRST; m <= (int)DOCK_METHOD_LAST; m++) {
        dock_law_params_t params;
        dock_law_state_t state;
        dock_output_t out;
        int st = (int)dock_law_default_params((dock_method_t)m, 0.1f, &params);
        st += (int)dock_law_init(&state, &params);
        st += (int)dock_law_step(&state, &params, &input, &out);
        g_status_sum = g_status_sum + st;
        g_heading_sum = g_heading_sum + out.heading_ref_rad;
    }
    return 0;
}
