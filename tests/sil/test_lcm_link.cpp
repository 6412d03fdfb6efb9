// Check suite of the link between a run's bus and a real LCM (sil/messaging/lcm_link.hpp), on
// LCM's in-process memq:// provider (no network): every bus message forwarded in publish order
// with its counts and bytes; inbound messages decoded onto the bus, delivered only at its drain
// and not forwarded back; a message of another type dropped and counted; the handshake's send and
// receive; a URL LCM refuses; a bounded wait.
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <dock/thruster_cmd_t.hpp>
#include <dock/usbl_fix_t.hpp>

#include "sil/messaging/bus.hpp"
#include "sil/messaging/lcm_link.hpp"
#include "throws.hpp"

#include <check.h>  // last: its fail macro clashes with std headers

namespace {

dock::thruster_cmd_t cmd(int64_t t, double s) {
    dock::thruster_cmd_t m{};
    m.utime = t;
    m.setpoint[0] = s;
    m.setpoint[1] = -s / 3.0;
    m.setpoint[2] = 1e-300;
    return m;
}

dock::usbl_fix_t usbl(int64_t t) {
    dock::usbl_fix_t m{};
    m.utime = t;
    m.utime_measured = t - 1234;
    m.range_m = 61.25;
    m.bearing_rad = -0.1;
    m.station_rel_x_m = 1.0 / 7.0;
    m.is_outlier = 1;
    return m;
}

// What arrives: (channel, utime) in order, and the last message of each type.
struct Sink {
    std::vector<std::pair<std::string, int64_t>> seen;
    dock::thruster_cmd_t last_cmd{};
    dock::usbl_fix_t last_usbl{};
    void on_cmd(const dock::thruster_cmd_t& m) {
        seen.emplace_back(sil::channel::kThrusterCmd, m.utime);
        last_cmd = m;
    }
    void on_usbl(const dock::usbl_fix_t& m) {
        seen.emplace_back(sil::channel::kUsblFix, m.utime);
        last_usbl = m;
    }
    void on_bus_cmd(const lcm::ReceiveBuffer*, const std::string&, const dock::thruster_cmd_t* m) { on_cmd(*m); }
};

// memq delivers only inside handle; drain its queue.
int drain_wire(sil::LcmLink& link) {
    int n = 0;
    while (link.handle(0) > 0)
        ++n;
    return n;
}

bool same_cmd(const dock::thruster_cmd_t& a, const dock::thruster_cmd_t& b) {
    return a.utime == b.utime && a.setpoint[0] == b.setpoint[0] && a.setpoint[1] == b.setpoint[1] &&
           a.setpoint[2] == b.setpoint[2];
}

}  // namespace

START_TEST(test_forward_in_order) {
    sil::Bus bus;
    Sink local, wire;
    bus.subscribe(sil::channel::kThrusterCmd, &Sink::on_bus_cmd, &local);
    sil::LcmLink link("memq://");
    link.forward_from(bus);
    link.receive(sil::channel::kThrusterCmd, &Sink::on_cmd, &wire);
    link.receive(sil::channel::kUsblFix, &Sink::on_usbl, &wire);
    const dock::thruster_cmd_t c1 = cmd(100, 0.5), c2 = cmd(300, -0.75);
    const dock::usbl_fix_t u1 = usbl(200);
    bus.publish(sil::channel::kThrusterCmd, c1);
    bus.publish(sil::channel::kUsblFix, u1);
    bus.publish(sil::channel::kThrusterCmd, c2);
    ck_assert_int_eq(drain_wire(link), 0);  // nothing on the wire before the bus delivers
    bus.drain();
    ck_assert_int_eq(drain_wire(link), 3);
    ck_assert_uint_eq(wire.seen.size(), 3);
    ck_assert_str_eq(wire.seen[0].first.c_str(), "THRUSTER_CMD");
    ck_assert_int_eq(wire.seen[0].second, 100);
    ck_assert_str_eq(wire.seen[1].first.c_str(), "USBL_FIX");
    ck_assert_int_eq(wire.seen[1].second, 200);
    ck_assert_int_eq(wire.seen[2].second, 300);
    ck_assert(same_cmd(wire.last_cmd, c2));
    ck_assert(wire.last_usbl.utime_measured == u1.utime_measured && wire.last_usbl.range_m == u1.range_m &&
              wire.last_usbl.station_rel_x_m == u1.station_rel_x_m && wire.last_usbl.is_outlier == 1);
    ck_assert_uint_eq(local.seen.size(), 2);  // the bus's own subscriber still gets its messages
    ck_assert_int_eq(link.sent(sil::channel::kThrusterCmd), 2);
    ck_assert_int_eq(link.sent(sil::channel::kUsblFix), 1);
    ck_assert_int_eq(link.messages_sent(), 3);
    ck_assert_int_eq(link.bytes_sent(), 2 * c1.getEncodedSize() + u1.getEncodedSize());
    ck_assert_int_eq(link.messages_received(), 0);  // handshake receives are not counted
    ck_assert(!link.broken());
}
END_TEST

START_TEST(test_inbound_onto_the_bus) {
    sil::Bus bus;
    Sink local;
    bus.subscribe(sil::channel::kThrusterCmd, &Sink::on_bus_cmd, &local);
    sil::LcmLink link("memq://");
    link.inbound<dock::thruster_cmd_t>(bus, sil::channel::kThrusterCmd);
    link.forward_from(bus);
    const dock::thruster_cmd_t c = cmd(4200, 0.125);
    ck_assert(link.send(sil::channel::kThrusterCmd, c));
    ck_assert_int_eq(drain_wire(link), 1);
    ck_assert_uint_eq(local.seen.size(), 0);  // queued on the bus, delivered at its drain
    ck_assert(!bus.empty());
    bus.drain();
    ck_assert_uint_eq(local.seen.size(), 1);
    ck_assert(same_cmd(local.last_cmd, c));
    ck_assert_int_eq(link.received(sil::channel::kThrusterCmd), 1);
    ck_assert_int_eq(link.messages_received(), 1);
    // not forwarded back to the wire (memq would deliver it to the inbound subscription again)
    ck_assert_int_eq(drain_wire(link), 0);
    ck_assert_int_eq(link.sent(sil::channel::kThrusterCmd), 0);
    ck_assert_int_eq(link.messages_sent(), 0);
    ck_assert_int_eq(link.received(sil::channel::kThrusterCmd), 1);
}
END_TEST

START_TEST(test_other_type_dropped) {
    sil::Bus bus;
    Sink local;
    bus.subscribe(sil::channel::kThrusterCmd, &Sink::on_bus_cmd, &local);
    sil::LcmLink link("memq://");
    link.inbound<dock::thruster_cmd_t>(bus, sil::channel::kThrusterCmd);
    ck_assert(link.send(sil::channel::kThrusterCmd, usbl(7)));  // another type's fingerprint
    ck_assert_int_eq(drain_wire(link), 1);
    ck_assert(bus.empty());
    ck_assert_int_eq(link.undecodable(), 1);
    ck_assert_int_eq(link.received(sil::channel::kThrusterCmd), 0);
    ck_assert(!link.broken());
}
END_TEST

START_TEST(test_refused_url_and_bounded_wait) {
    ck_assert(sil_test::throws<std::runtime_error>([] { sil::LcmLink l("nosuch://x"); }));
    ck_assert(sil_test::throws<std::invalid_argument>([] { sil::LcmLink l(""); }));
    sil::LcmLink link("memq://");
    sil::Bus bus;
    ck_assert(sil_test::throws<std::logic_error>([&] {
        link.forward_from(bus);
        link.forward_from(bus);
    }));
    const auto t0 = std::chrono::steady_clock::now();
    ck_assert_int_eq(link.handle(50), 0);
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ck_assert_msg(waited >= 0.045 && waited < 5.0, "handle(50) waited %.3f s", waited);
}
END_TEST

int main() {
    Suite* s = suite_create("lcm_link");
    TCase* tc = tcase_create("memq");
    tcase_add_test(tc, test_forward_in_order);
    tcase_add_test(tc, test_inbound_onto_the_bus);
    tcase_add_test(tc, test_other_type_dropped);
    tcase_add_test(tc, test_refused_url_and_bounded_wait);
    suite_add_tcase(s, tc);
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? 0 : 1;
}
