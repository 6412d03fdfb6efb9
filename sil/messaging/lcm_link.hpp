// A real LCM beside a run's in-process bus (docs/sil-loop.md, "Three ways a run's messages
// travel"). The plant side and the vehicle side always talk to a sil::Bus; a link connects that
// bus to an lcm::LCM at a URL (udpm://, tcpq://, memq://, ...):
// - outbound (forward_from): every message of the bus is published on the wire, in publish order,
//   with the LCM encoding the event log holds (the bus's raw ".*" subscriber), except on the
//   channels the link brings in from the wire (they would travel back);
// - inbound (inbound<Msg>): messages received on a channel are decoded and published on the bus,
//   where the run's own subscribers get them at its next drain, in the order they arrived;
// - the split run's handshake (send / receive) goes straight to the wire, never into the bus or
//   the event log.
// Counts per channel let the two ends of a split run tell a lost message. A publish that fails
// breaks the link (nothing more is published: LCM's tcpq provider would try to reconnect, and
// print, on every later publish); broken() and failure() say so.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "sil/messaging/bus.hpp"

namespace sil {

class LcmLink {
  public:
    /// Opens an lcm::LCM at url; throws std::runtime_error naming the URL when LCM refuses it.
    explicit LcmLink(const std::string& url);
    ~LcmLink();
    LcmLink(const LcmLink&) = delete;
    LcmLink& operator=(const LcmLink&) = delete;

    const std::string& url() const { return url_; }

    /// Publishes every message of `bus` on the wire from now on (see above). Once per link.
    void forward_from(Bus& bus);

    /// Messages of type Msg received on `channel` are published on `bus` (a message that does not
    /// decode as Msg is dropped and counted in undecodable()).
    template <class Msg> void inbound(Bus& bus, const char* channel) {
        inbound_.push_back(std::unique_ptr<Receiver>(new IntoBus<Msg>(bus, channel)));
        subscribe(*inbound_.back(), true);
    }

    /// Handshake: handler->method(msg) for each message of type Msg received on `channel`.
    template <class Msg, class Handler>
    void receive(const char* channel, void (Handler::*method)(const Msg&), Handler* handler) {
        control_.push_back(std::unique_ptr<Receiver>(new ToHandler<Msg, Handler>(channel, method, handler)));
        subscribe(*control_.back(), false);
    }

    /// Handshake: publishes msg on `channel` directly on the wire. False when it failed (or the
    /// link was already broken).
    template <class Msg> bool send(const char* channel, const Msg& msg) {
        const int n = msg.getEncodedSize();
        if (n < 0) return fail(std::string("encoding the message on ") + channel + " failed");
        if (buf_.size() < static_cast<std::size_t>(n)) buf_.resize(static_cast<std::size_t>(n));
        if (msg.encode(buf_.data(), 0, n) != n)
            return fail(std::string("encoding the message on ") + channel + " failed");
        return publish(channel, buf_.data(), static_cast<std::size_t>(n), false);
    }

    /// Waits at most timeout_ms (>= 0) for one message and dispatches it: 1 one was handled, 0 the
    /// time ran out, -1 the link failed (broken() is then true).
    int handle(int timeout_ms);

    /// Messages this link forwarded from the bus on `channel` / received from the wire on it.
    std::int64_t sent(const char* channel) const;
    std::int64_t received(const char* channel) const;
    std::int64_t messages_sent() const { return messages_sent_; }  ///< forwarded from the bus
    std::int64_t bytes_sent() const { return bytes_sent_; }
    std::int64_t messages_received() const { return messages_received_; }  ///< into the bus
    std::int64_t undecodable() const { return undecodable_; }

    bool broken() const { return broken_; }
    const std::string& failure() const { return failure_; }

  private:
    struct Counter {
        std::string channel;
        std::int64_t sent = 0;
        std::int64_t received = 0;
    };
    struct Receiver {
        explicit Receiver(const char* c) : channel(c) {}
        virtual ~Receiver() = default;
        /// Decodes and hands on; false when the data is not one message of the type.
        virtual bool take(const lcm::ReceiveBuffer* rb) = 0;
        void on_message(const lcm::ReceiveBuffer* rb, const std::string& channel);
        std::string channel;
        LcmLink* link = nullptr;
        Counter* counter = nullptr;  // inbound receivers only
    };
    template <class Msg> static bool decode(const lcm::ReceiveBuffer* rb, Msg* m) {
        const int n = static_cast<int>(rb->data_size);
        return m->decode(rb->data, 0, n) == n;
    }
    template <class Msg> struct IntoBus final : Receiver {
        IntoBus(Bus& b, const char* c) : Receiver(c), bus(b) {}
        bool take(const lcm::ReceiveBuffer* rb) override {
            if (!decode(rb, &msg)) return false;
            bus.publish(channel.c_str(), msg);
            return true;
        }
        Bus& bus;
        Msg msg{};
    };
    template <class Msg, class Handler> struct ToHandler final : Receiver {
        using Method = void (Handler::*)(const Msg&);
        ToHandler(const char* c, Method m, Handler* h) : Receiver(c), method(m), handler(h) {}
        bool take(const lcm::ReceiveBuffer* rb) override {
            if (!decode(rb, &msg)) return false;
            (handler->*method)(msg);
            return true;
        }
        Method method;
        Handler* handler;
        Msg msg{};
    };

    void subscribe(Receiver& r, bool counted);
    void on_local(const lcm::ReceiveBuffer* rb, const std::string& channel);
    bool publish(const char* channel, const void* data, std::size_t size, bool forwarded);
    bool fail(const std::string& why);
    Counter& counter(const std::string& channel);
    const Counter* find(const char* channel) const;
    bool is_inbound(const std::string& channel) const;

    std::string url_;
    std::unique_ptr<lcm::LCM> lcm_;
    std::vector<std::unique_ptr<Receiver>> inbound_;
    std::vector<std::unique_ptr<Receiver>> control_;
    std::vector<std::unique_ptr<Counter>> counters_;
    std::vector<std::uint8_t> buf_;
    bool forwarding_ = false;
    int tcp_fd_ = -1;  // tcpq://: the socket to the hub
    std::int64_t messages_sent_ = 0;
    std::int64_t bytes_sent_ = 0;
    std::int64_t messages_received_ = 0;
    std::int64_t undecodable_ = 0;
    bool broken_ = false;
    std::string failure_;
};

}  // namespace sil
