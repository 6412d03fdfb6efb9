/* Deliberately bad "library" for the self-test of check_symbols.sh: it uses the heap, stdio,
 * a libc string function and a double-precision libm function, each of which must be reported. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double bad_symbols_use(const char *text, double x);

double bad_symbols_use(const char *text, double x)
{
    char *copy = malloc(strlen(text) + 1u);
    double y = 0.0;
    if (copy != NULL) {
        strcpy(copy, text);
        printf("%s\n", copy);
        y = sin(x);
        free(copy);
    }
    return y;
}
