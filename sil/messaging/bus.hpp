// The message path of one run (docs/sil-loop.md, "Speed"): the LCM types of lcmtypes/ handed from
// the plant side to the vehicle side of sil::run_one inside one thread, with the delivery rules of
// LCM's memq:// provider but without its system calls (memq writes a pipe on every publish and
// selects + reads it on every handle: three system calls per message).
//
// Rules (memq's, checked by tests/sil/test_bus.cpp):
// - publish queues a copy of the message if its channel has a subscriber and drops it otherwise;
// - drain delivers the queued messages in publish order; each message goes to every matching
//   subscription in the order they were made (a publish from inside a handler is queued behind
//   the others and delivered by the same drain);
// - typed subscribers get the message itself (the same values an LCM decode of it would give);
//   raw subscribers (the event log) get its LCM encoding, made once per message and only when a
//   raw subscriber takes it. A typed handler's ReceiveBuffer carries the encoding when one was made
//   for the message, else data = nullptr and data_size = 0; recv_utime is 0 (the bus has no clock).
// - a channel is a literal name or ".*" (every channel); other LCM patterns are rejected.
// - a message whose type differs from a typed subscriber's is an error (std::logic_error), where
//   LCM would print a decode error and skip the handler.
// No heap allocation per message once every channel has been used (the queue and the per-type
// message slots keep their capacity; strings inside messages keep theirs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <lcm/lcm-cpp.hpp>

namespace sil {

/// The channels of the contract (docs/design.md).
namespace channel {
constexpr const char* kNavEstimate = "NAV_ESTIMATE";
constexpr const char* kPlantTruth = "PLANT_TRUTH";
constexpr const char* kUsblFix = "USBL_FIX";
constexpr const char* kDvl = "DVL";
constexpr const char* kAhrsDepth = "AHRS_DEPTH";
constexpr const char* kGuidanceRef = "GUIDANCE_REF";
constexpr const char* kThrusterCmd = "THRUSTER_CMD";
constexpr const char* kThrusters = "THRUSTERS";
constexpr const char* kSectionCrossing = "SECTION_CROSSING";
constexpr const char* kRunResult = "RUN_RESULT";
// The split run's lock-step handshake (lcmtypes/lockstep.lcm): on the wire only, never on the bus.
constexpr const char* kSimStart = "SIM_START";
constexpr const char* kSimStep = "SIM_STEP";
constexpr const char* kVehicleState = "VEHICLE_STATE";
}  // namespace channel

class Bus {
  public:
    Bus() = default;
    Bus(const Bus&) = delete;
    Bus& operator=(const Bus&) = delete;

    /// A typed subscription, as lcm::LCM::subscribe: handler->method(rbuf, channel, msg).
    template <class Msg, class Handler>
    void subscribe(const std::string& channel,
                   void (Handler::*method)(const lcm::ReceiveBuffer*, const std::string&, const Msg*),
                   Handler* handler) {
        add(std::unique_ptr<Subscriber>(new Typed<Msg, Handler>(channel, method, handler)));
    }
    /// A raw subscription (the LCM encoding), as lcm::LCM::subscribe: handler->method(rbuf, channel).
    template <class Handler>
    void subscribe(const std::string& channel, void (Handler::*method)(const lcm::ReceiveBuffer*, const std::string&),
                   Handler* handler) {
        add(std::unique_ptr<Subscriber>(new Raw<Handler>(channel, method, handler)));
    }

    /// Wiring checks of run_one: a ".*" subscription exists / `channel` has a subscriber
    /// (std::logic_error naming it otherwise). Delivery follows the subscriptions alone.
    void listen_all() const;
    void listen(const char* channel) const;

    /// Queues a copy of msg on `channel` (dropped when nobody subscribed to it).
    template <class Msg> void publish(const char* channel, const Msg& msg) {
        Channel& c = channel_for(channel);
        if (c.subscribers.empty()) {
            return;
        }
        Pool<Msg>& pool = pool_for<Msg>(c);
        queue_.push_back(Pending{&c, &pool, pool.push(msg)});
    }

    /// Delivers every queued message (and those its handlers publish) in order. If a handler
    /// throws, the messages behind it stay queued and the exception propagates. Handlers may
    /// publish but not drain or subscribe (std::logic_error).
    void drain();
    /// True if nothing is queued.
    bool empty() const { return head_ == queue_.size(); }

  private:
    using TypeKey = const void*;
    template <class T> static TypeKey type_key() {
        static const char key = 0;
        return &key;
    }

    struct Subscriber {
        Subscriber(const std::string& pattern, TypeKey type, const char* type_name);
        virtual ~Subscriber() = default;
        virtual void deliver(const lcm::ReceiveBuffer* rbuf, const std::string& channel, const void* msg) = 0;
        bool matches(const std::string& channel) const { return all || channel == pattern; }
        std::string pattern;
        bool all;               // ".*"
        TypeKey type;           // nullptr: raw
        const char* type_name;  // for errors
    };
    template <class Msg, class Handler> struct Typed final : Subscriber {
        using Method = void (Handler::*)(const lcm::ReceiveBuffer*, const std::string&, const Msg*);
        Typed(const std::string& p, Method m, Handler* h)
            : Subscriber(p, type_key<Msg>(), Msg::getTypeName()), method(m), handler(h) {}
        void deliver(const lcm::ReceiveBuffer* rbuf, const std::string& channel, const void* msg) override {
            (handler->*method)(rbuf, channel, static_cast<const Msg*>(msg));
        }
        Method method;
        Handler* handler;
    };
    template <class Handler> struct Raw final : Subscriber {
        using Method = void (Handler::*)(const lcm::ReceiveBuffer*, const std::string&);
        Raw(const std::string& p, Method m, Handler* h) : Subscriber(p, nullptr, "raw"), method(m), handler(h) {}
        void deliver(const lcm::ReceiveBuffer* rbuf, const std::string& channel, const void*) override {
            (handler->*method)(rbuf, channel);
        }
        Method method;
        Handler* handler;
    };

    // Copies of the queued messages of one type; slots are reused after a drain (a deque keeps the
    // slots in place while handlers publish more).
    struct PoolBase {
        PoolBase(TypeKey t, const char* n) : type(t), type_name(n) {}
        virtual ~PoolBase() = default;
        virtual const void* get(std::size_t slot) const = 0;
        /// The LCM encoding of a slot into buf; returns its size (std::runtime_error on failure).
        virtual std::size_t encode(std::size_t slot, std::vector<std::uint8_t>& buf,
                                   const std::string& channel) const = 0;
        TypeKey type;
        const char* type_name;
        std::size_t used = 0;
    };
    template <class Msg> struct Pool final : PoolBase {
        Pool() : PoolBase(type_key<Msg>(), Msg::getTypeName()) {}
        std::size_t push(const Msg& m) {
            if (used < slots.size()) {
                slots[used] = m;
            } else {
                slots.push_back(m);
            }
            return used++;
        }
        const void* get(std::size_t slot) const override { return &slots[slot]; }
        std::size_t encode(std::size_t slot, std::vector<std::uint8_t>& buf,
                           const std::string& channel) const override {
            const Msg& m = slots[slot];
            const int n = m.getEncodedSize();
            if (n < 0) {
                encode_failed(channel);
            }
            if (buf.size() < static_cast<std::size_t>(n)) {
                buf.resize(static_cast<std::size_t>(n));
            }
            if (m.encode(buf.data(), 0, n) != n) {
                encode_failed(channel);
            }
            return static_cast<std::size_t>(n);
        }
        std::deque<Msg> slots;
    };

    struct Channel {
        std::string name;
        std::vector<Subscriber*> subscribers;  // in subscription order
        bool has_raw = false;
        PoolBase* pool = nullptr;  // the pool of the type published last
    };
    struct Pending {
        Channel* channel;
        PoolBase* pool;
        std::size_t slot;
    };

    [[noreturn]] static void encode_failed(const std::string& channel);
    void add(std::unique_ptr<Subscriber> s);
    Channel& channel_for(const char* name);
    void match(Channel& c) const;
    void deliver(const Pending& p);
    PoolBase* find_pool(TypeKey type) const;
    void add_pool(std::unique_ptr<PoolBase> p);

    template <class Msg> Pool<Msg>& pool_for(Channel& c) {
        if (c.pool == nullptr || c.pool->type != type_key<Msg>()) {
            PoolBase* p = find_pool(type_key<Msg>());
            if (p == nullptr) {
                p = new Pool<Msg>();
                add_pool(std::unique_ptr<PoolBase>(p));
            }
            c.pool = p;
        }
        return *static_cast<Pool<Msg>*>(c.pool);
    }

    std::vector<std::unique_ptr<Subscriber>> subscribers_;
    std::deque<Channel> channels_;  // stable addresses for Pending
    std::vector<std::unique_ptr<PoolBase>> pools_;
    std::vector<Pending> queue_;
    std::size_t head_ = 0;               // next message to deliver
    bool draining_ = false;              // inside drain (no nested drain or subscribe)
    std::vector<std::uint8_t> encoded_;  // the current message's encoding
};

}  // namespace sil
