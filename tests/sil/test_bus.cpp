// Check suite of the in-process message path (sil/bus.hpp): memq's delivery rules (drop without a
// subscriber, FIFO, delivery only in drain, subscription order), typed and raw delivery (the raw
// bytes are the LCM encoding), publishing from a handler, errors (patterns, type mismatches,
// nested drain, a throwing handler), no heap per message, and a random script delivered
// identically by sil::Bus and by LCM's own memq:// provider.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include <dock/run_result_t.hpp>
#include <dock/thruster_cmd_t.hpp>
#include <dock/usbl_fix_t.hpp>

#include "sil/messaging/bus.hpp"
#include "throws.hpp"

#include <check.h>  // last: its fail macro clashes with std headers

#include "alloc_counter.hpp"  // g_alloc_count

namespace {

dock::usbl_fix_t usbl(int64_t t, double range) {
    dock::usbl_fix_t m{};
    m.utime = t;
    m.utime_measured = t - 7;
    m.range_m = range;
    m.bearing_rad = -0.25;
    m.elevation_rad = 0.125;
    m.station_rel_x_m = range * 0.5;
    m.station_rel_y_m = -1.0 / 3.0;
    m.station_rel_z_m = 1e-300;
    m.is_outlier = static_cast<int8_t>(t % 2);
    return m;
}

dock::thruster_cmd_t cmd(int64_t t, double s) {
    dock::thruster_cmd_t m{};
    m.utime = t;
    m.setpoint[0] = s;
    m.setpoint[1] = -s;
    m.setpoint[2] = s * 0.5;
    return m;
}

dock::run_result_t result(int64_t seed, const std::string& method) {
    dock::run_result_t m{};
    m.schema_version = 1;
    m.method = method;
    m.outcome_name = "docked";
    m.seed = seed;
    m.sim_time_s = 0.1 * static_cast<double>(seed);
    return m;
}

using sil_test::throws;

template <class Msg> std::string encoding(const Msg& m) {
    std::string s(static_cast<std::size_t>(m.getEncodedSize()), '\0');
    m.encode(&s[0], 0, static_cast<int>(s.size()));
    return s;
}

// Records what it receives, "<tag>:<channel>:<the message's encoding>" per delivery, into a log
// that several recorders may share (to see the order across subscribers).
struct Recorder {
    std::vector<std::string> own;
    std::vector<std::string>& log = own;
    std::string tag = "r";
    bool saw_rb_data = false;
    Recorder() = default;
    Recorder(std::vector<std::string>& shared, const char* t) : log(shared), tag(t) {}
    void raw(const lcm::ReceiveBuffer* rb, const std::string& ch) {
        log.push_back(tag + ":" + ch + ":" + std::string(static_cast<const char*>(rb->data), rb->data_size));
    }
    void on_usbl(const lcm::ReceiveBuffer* rb, const std::string& ch, const dock::usbl_fix_t* m) {
        saw_rb_data = saw_rb_data || rb->data != nullptr;
        log.push_back(tag + ":" + ch + ":" + encoding(*m));
    }
    void on_cmd(const lcm::ReceiveBuffer*, const std::string& ch, const dock::thruster_cmd_t* m) {
        log.push_back(tag + ":" + ch + ":" + encoding(*m));
    }
    void on_result(const lcm::ReceiveBuffer*, const std::string& ch, const dock::run_result_t* m) {
        log.push_back(tag + ":" + ch + ":" + encoding(*m));
    }
};

}  // namespace

START_TEST(test_drop_order_and_deferral) {
    sil::Bus bus;
    std::vector<std::string> log;
    Recorder a(log, "a"), b(log, "b");
    bus.subscribe("USBL_FIX", &Recorder::on_usbl, &a);
    bus.subscribe("THRUSTER_CMD", &Recorder::on_cmd, &a);
    bus.subscribe("USBL_FIX", &Recorder::on_usbl, &b);
    bus.publish("DVL", usbl(1, 1.0));  // nobody subscribed: dropped
    ck_assert(bus.empty());
    bus.publish("USBL_FIX", usbl(2, 2.0));
    bus.publish("THRUSTER_CMD", cmd(3, 0.5));
    bus.publish("USBL_FIX", usbl(4, 4.0));
    ck_assert(!bus.empty());
    ck_assert_uint_eq(log.size(), 0);  // nothing before drain
    bus.drain();
    ck_assert(bus.empty());
    // Publish order, and per message the subscriptions in the order they were made.
    const std::vector<std::string> want = {
        "a:USBL_FIX:" + encoding(usbl(2, 2.0)), "b:USBL_FIX:" + encoding(usbl(2, 2.0)),
        "a:THRUSTER_CMD:" + encoding(cmd(3, 0.5)), "a:USBL_FIX:" + encoding(usbl(4, 4.0)),
        "b:USBL_FIX:" + encoding(usbl(4, 4.0))};
    ck_assert_uint_eq(log.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        ck_assert_msg(log[i] == want[i], "delivery %zu differs", i);
    }
    ck_assert(!a.saw_rb_data && !b.saw_rb_data);  // no raw subscriber: no encoding made
    bus.drain();                                  // an empty drain delivers nothing
    ck_assert_uint_eq(log.size(), want.size());
}
END_TEST

START_TEST(test_raw_gets_the_encoding) {
    sil::Bus bus;
    Recorder all, typed;
    all.tag = "all";
    typed.tag = "t";
    bus.subscribe(".*", &Recorder::raw, &all);
    bus.subscribe("USBL_FIX", &Recorder::on_usbl, &typed);
    bus.listen_all();
    bus.listen("USBL_FIX");
    bus.listen("ANYTHING");  // ".*" matches every channel
    const dock::run_result_t r = result(42, "cross-track");
    bus.publish("RUN_RESULT", r);  // only the raw subscriber takes it
    bus.publish("USBL_FIX", usbl(5, 3.5));
    bus.drain();
    ck_assert_uint_eq(all.log.size(), 2);
    ck_assert(all.log[0] == "all:RUN_RESULT:" + encoding(r));
    ck_assert(all.log[1] == "all:USBL_FIX:" + encoding(usbl(5, 3.5)));
    ck_assert_uint_eq(typed.log.size(), 1);
    ck_assert(typed.saw_rb_data);  // the raw subscriber's encoding is passed on
    // The bytes decode to the published message (LCM's decode, hash included).
    dock::run_result_t back;
    const std::string bytes = all.log[0].substr(std::strlen("all:RUN_RESULT:"));
    ck_assert_int_eq(back.decode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
    ck_assert_str_eq(back.method.c_str(), "cross-track");
    ck_assert_int_eq(back.seed, 42);
}
END_TEST

namespace {
// Publishes a THRUSTER_CMD from inside its USBL_FIX handler.
struct Replier {
    sil::Bus* bus = nullptr;
    Recorder* rec = nullptr;
    int nested = 0;  // 1: drain from the handler, 2: subscribe from the handler
    void on_usbl(const lcm::ReceiveBuffer* rb, const std::string& ch, const dock::usbl_fix_t* m) {
        rec->on_usbl(rb, ch, m);
        if (nested == 1) {
            bus->drain();
        } else if (nested == 2) {
            bus->subscribe("DVL", &Recorder::on_usbl, rec);
        }
        bus->publish("THRUSTER_CMD", cmd(m->utime, 0.25));
    }
};
struct Thrower {
    int calls = 0;
    void on_usbl(const lcm::ReceiveBuffer*, const std::string&, const dock::usbl_fix_t*) {
        if (++calls == 1) {
            throw std::runtime_error("handler failed");
        }
    }
};
}  // namespace

START_TEST(test_publish_from_handler) {
    sil::Bus bus;
    Recorder rec;
    Replier rep;
    rep.bus = &bus;
    rep.rec = &rec;
    bus.subscribe("USBL_FIX", &Replier::on_usbl, &rep);
    bus.subscribe("THRUSTER_CMD", &Recorder::on_cmd, &rec);
    bus.publish("USBL_FIX", usbl(10, 1.0));
    bus.publish("USBL_FIX", usbl(20, 2.0));
    bus.drain();
    // Both fixes first (queued before the replies), then the two replies, all in one drain.
    ck_assert_uint_eq(rec.log.size(), 4);
    ck_assert(rec.log[0] == "r:USBL_FIX:" + encoding(usbl(10, 1.0)));
    ck_assert(rec.log[1] == "r:USBL_FIX:" + encoding(usbl(20, 2.0)));
    ck_assert(rec.log[2] == "r:THRUSTER_CMD:" + encoding(cmd(10, 0.25)));
    ck_assert(rec.log[3] == "r:THRUSTER_CMD:" + encoding(cmd(20, 0.25)));
    ck_assert(bus.empty());
}
END_TEST

START_TEST(test_errors) {
    sil::Bus bus;
    Recorder rec;
    // Patterns: a name or ".*" only.
    const char* bad[] = {"", "USBL.*", "A|B", "^X$", "a b"};
    for (const char* p : bad) {
        ck_assert_msg(throws<std::invalid_argument>([&] { bus.subscribe(p, &Recorder::on_usbl, &rec); }),
                      "pattern '%s' accepted", p);
    }
    // Wiring checks.
    ck_assert(throws<std::logic_error>([&] { bus.listen_all(); }));
    ck_assert(throws<std::logic_error>([&] { bus.listen("USBL_FIX"); }));
    // A message of another type than the subscriber's.
    bus.subscribe("USBL_FIX", &Recorder::on_usbl, &rec);
    bus.publish("USBL_FIX", cmd(1, 0.5));
    bool threw = false;
    try {
        bus.drain();
    } catch (const std::logic_error& e) {
        threw = std::string(e.what()).find("thruster_cmd_t") != std::string::npos;
    }
    ck_assert(threw);
    ck_assert_uint_eq(rec.log.size(), 0);
}
END_TEST

START_TEST(test_nested_drain_and_throwing_handler) {
    for (int nested = 1; nested <= 2; ++nested) {
        sil::Bus bus;
        Recorder rec;
        Replier rep;
        rep.bus = &bus;
        rep.rec = &rec;
        rep.nested = nested;
        bus.subscribe("USBL_FIX", &Replier::on_usbl, &rep);
        bus.publish("USBL_FIX", usbl(1, 1.0));
        ck_assert(throws<std::logic_error>([&] { bus.drain(); }));
    }
    // A throwing handler: the messages behind it stay queued for the next drain.
    sil::Bus bus;
    Thrower thr;
    Recorder rec;
    bus.subscribe("USBL_FIX", &Thrower::on_usbl, &thr);
    bus.subscribe("USBL_FIX", &Recorder::on_usbl, &rec);
    bus.publish("USBL_FIX", usbl(1, 1.0));
    bus.publish("USBL_FIX", usbl(2, 2.0));
    ck_assert(throws<std::runtime_error>([&] { bus.drain(); }));
    ck_assert(!bus.empty());
    ck_assert_uint_eq(rec.log.size(), 0);  // the first message stopped at the thrower
    bus.drain();
    ck_assert(bus.empty());
    ck_assert_uint_eq(rec.log.size(), 1);
    ck_assert(rec.log[0] == "r:USBL_FIX:" + encoding(usbl(2, 2.0)));
}
END_TEST

namespace {
struct Counter {
    long n = 0;
    double sum = 0.0;
    std::size_t bytes = 0;
    void raw(const lcm::ReceiveBuffer* rb, const std::string&) { bytes += rb->data_size; }
    void on_usbl(const lcm::ReceiveBuffer*, const std::string&, const dock::usbl_fix_t* m) {
        ++n;
        sum += m->range_m;
    }
    void on_result(const lcm::ReceiveBuffer*, const std::string&, const dock::run_result_t* m) {
        ++n;
        bytes += m->method.size();
    }
};
}  // namespace

START_TEST(test_no_heap_per_message) {
    sil::Bus bus;
    Counter c;
    bus.subscribe(".*", &Counter::raw, &c);
    bus.subscribe("USBL_FIX", &Counter::on_usbl, &c);
    bus.subscribe("RUN_RESULT", &Counter::on_result, &c);
    const dock::run_result_t r = result(7, "sliding-path");
    const auto round = [&](int k) {
        for (int i = 0; i < 3; ++i) {
            bus.publish("USBL_FIX", usbl(k * 10 + i, 1.0));
        }
        bus.publish("RUN_RESULT", r);
        bus.publish("THRUSTERS", cmd(k, 0.1));
        bus.drain();
    };
    round(0);  // warm-up: channels, pools, queue, encoding buffer
    round(1);
    const long before = g_alloc_count;
    for (int k = 2; k < 1000; ++k) {
        round(k);
    }
    ck_assert_int_eq(g_alloc_count - before, 0);
    ck_assert_int_eq(c.n, 1000 * 4);
}
END_TEST

namespace {
// The same random script through sil::Bus and through LCM's memq:// provider (handled with
// handleTimeout(0) until the queue is empty): every subscriber must see the same deliveries.
template <class Sink> void run_script(Sink& sink, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> what(0, 6);
    for (int k = 0; k < 400; ++k) {
        const int w = what(rng);
        const int64_t t = k;
        switch (w) {
        case 0: sink.publish("USBL_FIX", usbl(t, 0.5 * k)); break;
        case 1: sink.publish("THRUSTER_CMD", cmd(t, 0.001 * k)); break;
        case 2: sink.publish("RUN_RESULT", result(t, k % 2 ? "pgcc" : "fuzzy")); break;
        case 3: sink.publish("DVL", usbl(t, 1.0)); break;  // only ".*" takes it
        default: sink.drain(); break;
        }
    }
    sink.drain();
}
struct BusSink {
    sil::Bus bus;
    template <class M> void publish(const char* c, const M& m) { bus.publish(c, m); }
    void drain() { bus.drain(); }
};
struct MemqSink {
    lcm::LCM lc{"memq://"};
    template <class M> void publish(const char* c, const M& m) { lc.publish(c, &m); }
    void drain() {
        while (lc.handleTimeout(0) > 0) {}
    }
};
}  // namespace

START_TEST(test_same_as_memq) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        std::vector<std::string> blog, mlog;
        Recorder ba(blog, "all"), b1(blog, "1"), b2(blog, "2"), ma(mlog, "all"), m1(mlog, "1"), m2(mlog, "2");
        BusSink bs;
        MemqSink ms;
        ck_assert(ms.lc.good());
        // Same subscriptions, same order: a raw ".*" between two typed ones.
        bs.bus.subscribe("USBL_FIX", &Recorder::on_usbl, &b1);
        bs.bus.subscribe(".*", &Recorder::raw, &ba);
        bs.bus.subscribe("THRUSTER_CMD", &Recorder::on_cmd, &b2);
        bs.bus.subscribe("RUN_RESULT", &Recorder::on_result, &b2);
        ms.lc.subscribe("USBL_FIX", &Recorder::on_usbl, &m1);
        ms.lc.subscribe(".*", &Recorder::raw, &ma);
        ms.lc.subscribe("THRUSTER_CMD", &Recorder::on_cmd, &m2);
        ms.lc.subscribe("RUN_RESULT", &Recorder::on_result, &m2);
        run_script(bs, seed);
        run_script(ms, seed);
        ck_assert_uint_gt(mlog.size(), 300);
        ck_assert_uint_eq(blog.size(), mlog.size());
        for (std::size_t i = 0; i < mlog.size(); ++i) {
            ck_assert_msg(blog[i] == mlog[i], "seed %u: delivery %zu differs", seed, i);
        }
    }
}
END_TEST

int main() {
    Suite* s = suite_create("bus");
    TCase* tc = tcase_create("delivery");
    tcase_add_test(tc, test_drop_order_and_deferral);
    tcase_add_test(tc, test_raw_gets_the_encoding);
    tcase_add_test(tc, test_publish_from_handler);
    tcase_add_test(tc, test_same_as_memq);
    suite_add_tcase(s, tc);
    tc = tcase_create("errors");
    tcase_add_test(tc, test_errors);
    tcase_add_test(tc, test_nested_drain_and_throwing_handler);
    suite_add_tcase(s, tc);
    tc = tcase_create("cost");
    tcase_add_test(tc, test_no_heap_per_message);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
