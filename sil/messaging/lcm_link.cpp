// A real LCM beside a run's in-process bus: see sil/messaging/lcm_link.hpp.
#include "sil/messaging/lcm_link.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

namespace sil {

namespace {
// Messages an inbound subscription may hold between two handle calls (LCM's default is 30; the
// lock-step sends a handful per tick, the bound only keeps a flooding peer from exhausting memory).
constexpr int kQueueCapacity = 4096;
}  // namespace

LcmLink::LcmLink(const std::string& url) : url_(url) {
    if (url.empty()) throw std::invalid_argument("LCM link: empty URL");
    lcm_.reset(new lcm::LCM(url));
    if (!lcm_->good()) {
        throw std::runtime_error("LCM refused the URL '" + url +
                                 "' (a provider://network?options URL, e.g. "
                                 "udpm://239.255.76.67:7667?ttl=0 or tcpq://127.0.0.1:7700)");
    }
    if (url.compare(0, 7, "tcpq://") == 0) {
        // LCM's tcpq provider, and the hub of lcm.jar, write a message in five small sends; with
        // Nagle's algorithm on and the receiver's acknowledgement delayed, each lock-step exchange
        // would wait tens of ms. No delay on our sends; quick acknowledgements on receipt (set
        // again before every wait: the kernel leaves quick-ack mode by itself).
        tcp_fd_ = lcm_->getFileno();
        const int one = 1;
        if (tcp_fd_ >= 0) (void)setsockopt(tcp_fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    }
}

LcmLink::~LcmLink() = default;

void LcmLink::Receiver::on_message(const lcm::ReceiveBuffer* rb, const std::string&) {
    if (!take(rb)) {
        ++link->undecodable_;
        return;
    }
    if (counter != nullptr) {
        ++counter->received;
        ++link->messages_received_;
    }
}

void LcmLink::subscribe(Receiver& r, bool counted) {
    r.link = this;
    if (counted) r.counter = &counter(r.channel);
    lcm::Subscription* s = lcm_->subscribe(r.channel, &Receiver::on_message, &r);
    if (s == nullptr) throw std::runtime_error("LCM link: cannot subscribe to " + r.channel + " on " + url_);
    s->setQueueCapacity(kQueueCapacity);
}

void LcmLink::forward_from(Bus& bus) {
    if (forwarding_) throw std::logic_error("LcmLink::forward_from called twice");
    forwarding_ = true;
    bus.subscribe(".*", &LcmLink::on_local, this);
}

bool LcmLink::is_inbound(const std::string& channel) const {
    for (const std::unique_ptr<Receiver>& r : inbound_) {
        if (r->channel == channel) return true;
    }
    return false;
}

void LcmLink::on_local(const lcm::ReceiveBuffer* rb, const std::string& channel) {
    if (is_inbound(channel)) return;  // it came from the wire
    (void)publish(channel.c_str(), rb->data, rb->data_size, true);
}

bool LcmLink::publish(const char* channel, const void* data, std::size_t size, bool forwarded) {
    if (broken_) return false;
    if (lcm_->publish(channel, data, static_cast<unsigned int>(size)) != 0) {
        return fail(std::string("publishing on ") + channel + " failed (" + url_ + ")");
    }
    if (forwarded) {
        ++counter(channel).sent;
        ++messages_sent_;
        bytes_sent_ += static_cast<std::int64_t>(size);
    }
    return true;
}

int LcmLink::handle(int timeout_ms) {
    if (broken_) return -1;
    if (tcp_fd_ >= 0) {
        const int one = 1;
        (void)setsockopt(tcp_fd_, IPPROTO_TCP, TCP_QUICKACK, &one, sizeof one);
    }
    const int r = lcm_->handleTimeout(timeout_ms < 0 ? 0 : timeout_ms);
    if (r > 0) return 1;
    if (r == 0) return 0;
    if (errno == EINTR) return 0;  // a signal: the caller's deadline decides
    fail("receiving from " + url_ + " failed");
    return -1;
}

bool LcmLink::fail(const std::string& why) {
    if (!broken_) {
        broken_ = true;
        failure_ = why;
    }
    return false;
}

LcmLink::Counter& LcmLink::counter(const std::string& channel) {
    for (const std::unique_ptr<Counter>& c : counters_) {
        if (c->channel == channel) return *c;
    }
    counters_.push_back(std::unique_ptr<Counter>(new Counter));
    counters_.back()->channel = channel;
    return *counters_.back();
}

const LcmLink::Counter* LcmLink::find(const char* channel) const {
    for (const std::unique_ptr<Counter>& c : counters_) {
        if (std::strcmp(c->channel.c_str(), channel) == 0) return c.get();
    }
    return nullptr;
}

std::int64_t LcmLink::sent(const char* channel) const {
    const Counter* c = find(channel);
    return c ? c->sent : 0;
}

std::int64_t LcmLink::received(const char* channel) const {
    const Counter* c = find(channel);
    return c ? c->received : 0;
}

}  // namespace sil
