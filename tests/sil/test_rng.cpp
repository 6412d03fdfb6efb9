// Check suite of the deterministic RNG and the run-seed derivation (sil/rng.hpp, sil/seed.hpp).
// Golden values: known answers of the published algorithms, and the independent Python
// implementation tests/sil/rng_reference.py (written from the algorithm descriptions; run it to
// regenerate the numbers below).
#include <check.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "sil/sensing/rng.hpp"
#include "sil/sensing/seed.hpp"

namespace {

// --------------------------------------------------------------------------- known answers

START_TEST(test_splitmix64_known_answer) {
    // A SplitMix64 generator seeded with 0 outputs 0xE220A8397B1DCDAF first (widely published
    // reference value of Vigna's splitmix64.c); mix64 is that step as a function of the state.
    ck_assert_uint_eq(sil::mix64(0), 0xE220A8397B1DCDAFULL);
}
END_TEST

START_TEST(test_xoshiro_known_answer) {
    // xoshiro256** from state {1, 2, 3, 4}, by hand:
    //   out1 = rotl(2 * 5, 7) * 9 = 1280 * 9 = 11520
    //   update: t = 2 << 17; s2 = 3^1 = 2; s3 = 4^2 = 6; s1 = 2^2 = 0; s0 = 1^6 = 7; s2 ^= t
    //   out2 = rotl(0 * 5, 7) * 9 = 0
    // out3, out4 from rng_reference.py: 1509978240, 1215971899390074240.
    sil::Rng r(0, 0);
    const std::uint64_t st[4] = {1, 2, 3, 4};
    r.set_state(st);
    ck_assert_uint_eq(r.next_u64(), 11520ULL);
    ck_assert_uint_eq(r.next_u64(), 0ULL);
    ck_assert_uint_eq(r.next_u64(), 1509978240ULL);
    ck_assert_uint_eq(r.next_u64(), 1215971899390074240ULL);
}
END_TEST

START_TEST(test_rng_golden_raw) {
    sil::Rng a(12345, 1);
    ck_assert_uint_eq(a.next_u64(), 0xE5B875F1671ED3DBULL);
    ck_assert_uint_eq(a.next_u64(), 0x8A1B94141C937AA2ULL);
    ck_assert_uint_eq(a.next_u64(), 0x8A42BC53564BEF8EULL);
    ck_assert_uint_eq(a.next_u64(), 0xB42697A7C9549BE6ULL);
    sil::Rng b(12345, 2);
    ck_assert_uint_eq(b.next_u64(), 0x72C759C41DAC3CC1ULL);
    ck_assert_uint_eq(b.next_u64(), 0x30A5E6CEF465CF93ULL);
}
END_TEST

START_TEST(test_rng_golden_uniform_normal) {
    // Exact equality: every operation is IEEE-754 + - * / sqrt (no libm), see rng.hpp.
    sil::Rng u(0, 0);
    ck_assert(u.uniform() == 0.5479969354209024);
    ck_assert(u.uniform() == 0.9544143600762116);
    ck_assert(u.uniform() == 0.4164741882313483);
    sil::Rng n(42, 7);
    const double want[5] = {1.4414869885948576, 0.4575445627933838, -1.717319084265995, 0.020280576444444254,
                            1.050220560208393};
    for (double w : want) {
        const double got = n.normal();
        ck_assert_msg(got == w, "normal %.17g != %.17g", got, w);
    }
}
END_TEST

START_TEST(test_det_log) {
    const double xs[] = {1e-300, 1e-10, 0.1, 0.5, 0.70710678, 0.9999, 1.0, 1.5, 3.0, 1e10, 1e300};
    for (double x : xs) {
        const double ref = std::log(x);
        ck_assert_msg(std::fabs(sil::det_log(x) - ref) <= 2e-16 * std::fmax(1.0, std::fabs(ref)), "det_log(%g)", x);
    }
    ck_assert(sil::det_log(1.0) == 0.0);
    ck_assert(std::isinf(sil::det_log(0.0)) && sil::det_log(0.0) < 0.0);
    ck_assert(std::isnan(sil::det_log(-1.0)));
    ck_assert(std::isnan(sil::det_log(std::numeric_limits<double>::quiet_NaN())));
    ck_assert(std::isinf(sil::det_log(std::numeric_limits<double>::infinity())));
}
END_TEST

// ----------------------------------------------------------------------------- determinism

START_TEST(test_same_seed_same_sequence) {
    sil::Rng a(987654321, 3);
    sil::Rng b(987654321, 3);
    for (int i = 0; i < 10000; ++i) {
        ck_assert_uint_eq(a.next_u64(), b.next_u64());
    }
    for (int i = 0; i < 1000; ++i) {
        ck_assert(a.normal() == b.normal());
    }
    // reseed restarts the sequence and drops the cached normal
    a.normal();
    a.reseed(5, 6);
    sil::Rng c(5, 6);
    for (int i = 0; i < 100; ++i) {
        ck_assert(a.normal() == c.normal());
    }
}
END_TEST

START_TEST(test_streams_and_seeds_differ) {
    sil::Rng s1(1000, 1);
    sil::Rng s2(1000, 2);
    sil::Rng s3(1001, 1);
    int eq12 = 0;
    int eq13 = 0;
    for (int i = 0; i < 1000; ++i) {
        const std::uint64_t a = s1.next_u64();
        eq12 += (a == s2.next_u64());
        eq13 += (a == s3.next_u64());
    }
    ck_assert_int_eq(eq12, 0);
    ck_assert_int_eq(eq13, 0);
    // correlation of two streams' normals is within noise: |rho| < 5 / sqrt(n)
    sil::Rng x(77, 1);
    sil::Rng y(77, 2);
    const int n = 100000;
    double sxy = 0.0;
    for (int i = 0; i < n; ++i) {
        sxy += x.normal() * y.normal();
    }
    ck_assert(std::fabs(sxy / n) < 5.0 / std::sqrt(static_cast<double>(n)));
}
END_TEST

// ---------------------------------------------------------------------------- distributions

START_TEST(test_uniform_statistics) {
    sil::Rng r(2024, 11);
    const int n = 200000;
    double sum = 0.0;
    double sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
        const double u = r.uniform();
        ck_assert(u >= 0.0 && u < 1.0);
        sum += u;
        sum2 += u * u;
    }
    const double mean = sum / n;
    const double var = sum2 / n - mean * mean;
    // U(0,1): mean 1/2, variance 1/12; bound 5 standard errors (sd of the mean sqrt(1/12/n),
    // sd of the variance estimate sqrt(1/180/n), since Var(U^2) - ... = 1/180 for U(0,1)).
    ck_assert(std::fabs(mean - 0.5) < 5.0 * std::sqrt(1.0 / 12.0 / n));
    ck_assert(std::fabs(var - 1.0 / 12.0) < 5.0 * std::sqrt(1.0 / 180.0 / n));
    sil::Rng r2(3, 3);
    for (int i = 0; i < 1000; ++i) {
        const double v = r2.uniform(-2.0, 5.0);
        ck_assert(v >= -2.0 && v < 5.0);
    }
}
END_TEST

START_TEST(test_normal_statistics) {
    sil::Rng r(31337, 4);
    const int n = 200000;
    double sum = 0.0;
    double sum2 = 0.0;
    double sum4 = 0.0;
    int beyond2 = 0;
    for (int i = 0; i < n; ++i) {
        const double z = r.normal();
        sum += z;
        sum2 += z * z;
        sum4 += z * z * z * z;
        beyond2 += (std::fabs(z) > 2.0);
    }
    const double mean = sum / n;
    const double var = sum2 / n - mean * mean;
    // N(0,1): sd of the mean 1/sqrt(n), sd of the variance estimate sqrt(2/n), fourth moment 3
    // (sd sqrt((105 - 9)/n)), P(|z| > 2) = 0.0455003 (erfc(2/sqrt 2)); 5-sigma bounds.
    ck_assert(std::fabs(mean) < 5.0 / std::sqrt(static_cast<double>(n)));
    ck_assert(std::fabs(var - 1.0) < 5.0 * std::sqrt(2.0 / n));
    ck_assert(std::fabs(sum4 / n - 3.0) < 5.0 * std::sqrt(96.0 / n));
    const double p2 = 0.0455003;
    ck_assert(std::fabs(static_cast<double>(beyond2) / n - p2) < 5.0 * std::sqrt(p2 * (1.0 - p2) / n));
    // scaled form
    sil::Rng s(8, 8);
    double ss = 0.0;
    for (int i = 0; i < 20000; ++i) {
        ss += s.normal(10.0, 0.5);
    }
    ck_assert(std::fabs(ss / 20000.0 - 10.0) < 5.0 * 0.5 / std::sqrt(20000.0));
}
END_TEST

START_TEST(test_bernoulli) {
    sil::Rng r(55, 5);
    const int n = 100000;
    int hits = 0;
    for (int i = 0; i < n; ++i) {
        hits += r.bernoulli(0.3);
    }
    ck_assert(std::fabs(static_cast<double>(hits) / n - 0.3) < 5.0 * std::sqrt(0.3 * 0.7 / n));
    for (int i = 0; i < 1000; ++i) {
        ck_assert(!r.bernoulli(0.0));
        ck_assert(r.bernoulli(1.0));
    }
}
END_TEST

// ------------------------------------------------------------------------------------ seeds

START_TEST(test_derive_seed_golden) {
    // From rng_reference.py: h = "libdock1"; h = mix64(h ^ field) for level, method, index, trial.
    ck_assert_uint_eq(sil::derive_seed(2, 3, 40, 7), 0x1BB0218591D3A694ULL);
    ck_assert_uint_eq(sil::derive_seed(1, 1, -1, 0), 0xB83EC1F8C18BB82DULL);
    // the chain written out with mix64 (first link by hand)
    std::uint64_t h = sil::kSeedDomain;
    h = sil::mix64(h ^ 2U);
    h = sil::mix64(h ^ 3U);
    h = sil::mix64(h ^ 40U);
    h = sil::mix64(h ^ 7U);
    ck_assert_uint_eq(h, sil::derive_seed(2, 3, 40, 7));
}
END_TEST

START_TEST(test_derive_seed_fields_matter) {
    const std::uint64_t base = sil::derive_seed(2, 4, 40, 10);
    ck_assert_uint_eq(base, sil::derive_seed(2, 4, 40, 10));
    ck_assert_uint_ne(base, sil::derive_seed(3, 4, 40, 10));
    ck_assert_uint_ne(base, sil::derive_seed(2, 5, 40, 10));
    ck_assert_uint_ne(base, sil::derive_seed(2, 4, 41, 10));
    ck_assert_uint_ne(base, sil::derive_seed(2, 4, 40, 11));
    // swapping fields gives another seed (the chain is order dependent)
    ck_assert_uint_ne(sil::derive_seed(1, 2, 3, 4), sil::derive_seed(2, 1, 3, 4));
    // all 3 x 7 x 81 x 50 identities of the study are distinct
    static std::uint64_t seeds[3 * 7 * 81 * 50];
    int k = 0;
    for (int l = 1; l <= 3; ++l)
        for (int m = 1; m <= 7; ++m)
            for (int c = 0; c < 81; ++c)
                for (int t = 0; t < 50; ++t)
                    seeds[k++] = sil::derive_seed(l, m, c, t);
    std::qsort(seeds, static_cast<std::size_t>(k), sizeof(seeds[0]), [](const void* a, const void* b) {
        const std::uint64_t x = *static_cast<const std::uint64_t*>(a);
        const std::uint64_t y = *static_cast<const std::uint64_t*>(b);
        return x < y ? -1 : (x > y ? 1 : 0);
    });
    for (int i = 1; i < k; ++i) {
        ck_assert_uint_ne(seeds[i - 1], seeds[i]);
    }
}
END_TEST

Suite* rng_suite() {
    Suite* s = suite_create("rng");
    TCase* tc = tcase_create("known_answers");
    tcase_add_test(tc, test_splitmix64_known_answer);
    tcase_add_test(tc, test_xoshiro_known_answer);
    tcase_add_test(tc, test_rng_golden_raw);
    tcase_add_test(tc, test_rng_golden_uniform_normal);
    tcase_add_test(tc, test_det_log);
    suite_add_tcase(s, tc);
    tc = tcase_create("determinism");
    tcase_add_test(tc, test_same_seed_same_sequence);
    tcase_add_test(tc, test_streams_and_seeds_differ);
    suite_add_tcase(s, tc);
    tc = tcase_create("distributions");
    tcase_add_test(tc, test_uniform_statistics);
    tcase_add_test(tc, test_normal_statistics);
    tcase_add_test(tc, test_bernoulli);
    suite_add_tcase(s, tc);
    tc = tcase_create("seeds");
    tcase_add_test(tc, test_derive_seed_golden);
    tcase_add_test(tc, test_derive_seed_fields_matter);
    suite_add_tcase(s, tc);
    return s;
}

}  // namespace

int main() {
    SRunner* sr = srunner_create(rng_suite());
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
