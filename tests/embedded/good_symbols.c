/* Clean "library" for the self-test of check_symbols.sh: single-precision libm only. */
#include <math.h>

float good_symbols_use(float x);

float good_symbols_use(float x)
{
    return sinf(x) + atan2f(x, 2.0f);
}
