#!/usr/bin/env python3
"""Independent reference of sil::Rng and sil::derive_seed (sil/sensing/rng.hpp, seed.hpp).

Written from the algorithm descriptions (SplitMix64, xoshiro256**, Marsaglia's polar method, the
atanh-series logarithm), not from the C++ code. Prints the golden values that
tests/sil/test_rng.cpp checks. Run: python3 tests/sil/rng_reference.py
"""
import math

M64 = (1 << 64) - 1
GOLDEN = 0x9E3779B97F4A7C15


def mix64(z):
    z = (z + GOLDEN) & M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & M64


LN2_HI = 6.93147180369123816490e-01
LN2_LO = 1.90821492927058770002e-10


def det_log(x):
    m, e = math.frexp(x)
    if m < 0.70710678118654752440:
        m *= 2.0
        e -= 1
    f = (m - 1.0) / (m + 1.0)
    f2 = f * f
    s = 1.0 / 23.0
    for k in range(21, 0, -2):
        s = s * f2 + 1.0 / k
    ln_m = 2.0 * f * s
    de = float(e)
    return de * LN2_HI + (ln_m + de * LN2_LO)


class Rng:
    def __init__(self, seed, stream):
        x = mix64((seed ^ mix64(stream)) & M64)
        self.s = [mix64((x + i * GOLDEN) & M64) for i in range(4)]
        self.cache = None

    def next_u64(self):
        s = self.s
        result = (rotl((s[1] * 5) & M64, 7) * 9) & M64
        t = (s[1] << 17) & M64
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = rotl(s[3], 45)
        return result

    def uniform(self):
        return (self.next_u64() >> 11) * 2.0 ** -53

    def normal(self):
        if self.cache is not None:
            v, self.cache = self.cache, None
            return v
        while True:
            u = 2.0 * self.uniform() - 1.0
            v = 2.0 * self.uniform() - 1.0
            s = u * u + v * v
            if 0.0 < s < 1.0:
                break
        mul = math.sqrt(-2.0 * det_log(s) / s)
        self.cache = v * mul
        return u * mul


def derive_seed(level, method, current_index, trial):
    h = 0x6C6962646F636B31
    for v in (level, method, current_index, trial):
        h = mix64(h ^ (v & M64))
    return h


if __name__ == "__main__":
    # SplitMix64 known answer: a generator seeded with 0 outputs 0xE220A8397B1DCDAF first.
    print("mix64(0) = 0x%016X" % mix64(0))
    r = Rng(12345, 1)
    print("Rng(12345, 1) next_u64 x4:", ", ".join("0x%016XULL" % r.next_u64() for _ in range(4)))
    r = Rng(12345, 2)
    print("Rng(12345, 2) next_u64 x2:", ", ".join("0x%016XULL" % r.next_u64() for _ in range(2)))
    r = Rng(0, 0)
    print("Rng(0, 0) uniform x3:", ", ".join(repr(r.uniform()) for _ in range(3)))
    r = Rng(42, 7)
    print("Rng(42, 7) normal x5:", ", ".join(repr(r.normal()) for _ in range(5)))
    for x in (1e-300, 0.1, 0.5, 0.9999, 1.0, 3.0, 1e300):
        print("det_log(%r) = %r  (math.log %r)" % (x, det_log(x), math.log(x)))
    print("derive_seed(2, 3, 40, 7) = 0x%016XULL" % derive_seed(2, 3, 40, 7))
    print("derive_seed(1, 1, -1, 0) = 0x%016XULL" % derive_seed(1, 1, -1, 0))
