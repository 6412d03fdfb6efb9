#include "sil/messaging/bus.hpp"

#include <cstring>
#include <stdexcept>

namespace sil {

namespace {

// LCM channel patterns are regular expressions; the bus takes literal names and ".*".
bool literal_channel(const std::string& c) {
    if (c.empty()) {
        return false;
    }
    for (const char ch : c) {
        const bool ok = (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                        ch == '-' || ch == '/';
        if (!ok) {
            return false;
        }
    }
    return true;
}

}  // namespace

Bus::Subscriber::Subscriber(const std::string& p, TypeKey t, const char* n)
    : pattern(p), all(p == ".*"), type(t), type_name(n) {
    if (!all && !literal_channel(p)) {
        throw std::invalid_argument("Bus::subscribe: channel '" + p +
                                    "' is neither a name (letters, digits, _ - /) nor \".*\"");
    }
}

void Bus::encode_failed(const std::string& channel) {
    throw std::runtime_error("Bus: encoding the message on channel '" + channel + "' failed");
}

void Bus::add(std::unique_ptr<Subscriber> s) {
    if (draining_) {
        throw std::logic_error("Bus::subscribe called from a handler during drain");
    }
    subscribers_.push_back(std::move(s));
    for (Channel& c : channels_) {
        match(c);
    }
}

void Bus::match(Channel& c) const {
    c.subscribers.clear();
    c.has_raw = false;
    for (const std::unique_ptr<Subscriber>& s : subscribers_) {
        if (s->matches(c.name)) {
            c.subscribers.push_back(s.get());
            c.has_raw = c.has_raw || s->type == nullptr;
        }
    }
}

Bus::Channel& Bus::channel_for(const char* name) {
    for (Channel& c : channels_) {
        if (std::strcmp(c.name.c_str(), name) == 0) {
            return c;
        }
    }
    channels_.emplace_back();
    Channel& c = channels_.back();
    c.name = name;
    match(c);
    return c;
}

Bus::PoolBase* Bus::find_pool(TypeKey type) const {
    for (const std::unique_ptr<PoolBase>& p : pools_) {
        if (p->type == type) {
            return p.get();
        }
    }
    return nullptr;
}

void Bus::add_pool(std::unique_ptr<PoolBase> p) { pools_.push_back(std::move(p)); }

void Bus::listen_all() const {
    for (const std::unique_ptr<Subscriber>& s : subscribers_) {
        if (s->all) {
            return;
        }
    }
    throw std::logic_error("Bus::listen_all: nothing subscribed to \".*\"");
}

void Bus::listen(const char* channel) const {
    for (const std::unique_ptr<Subscriber>& s : subscribers_) {
        if (s->matches(channel)) {
            return;
        }
    }
    throw std::logic_error(std::string("Bus::listen: nothing subscribed to channel '") + channel + "'");
}

void Bus::deliver(const Pending& p) {
    const Channel& c = *p.channel;
    lcm::ReceiveBuffer rb{};
    rb.data = nullptr;
    rb.data_size = 0;
    rb.recv_utime = 0;
    if (c.has_raw) {
        const std::size_t n = p.pool->encode(p.slot, encoded_, c.name);
        rb.data = encoded_.data();
        rb.data_size = static_cast<std::uint32_t>(n);
    }
    const void* msg = p.pool->get(p.slot);
    for (Subscriber* s : c.subscribers) {
        if (s->type != nullptr && s->type != p.pool->type) {
            throw std::logic_error("Bus: channel '" + c.name + "' carries " + p.pool->type_name +
                                   ", a subscriber expects " + s->type_name);
        }
        s->deliver(&rb, c.name, msg);
    }
}

void Bus::drain() {
    if (draining_) {
        throw std::logic_error("Bus::drain called from a handler during drain");
    }
    struct Guard {
        bool& flag;
        ~Guard() { flag = false; }
    } guard{draining_};
    draining_ = true;
    while (head_ < queue_.size()) {
        const Pending p = queue_[head_];
        ++head_;
        deliver(p);  // may publish: the queue grows behind head_
    }
    queue_.clear();
    head_ = 0;
    for (std::unique_ptr<PoolBase>& pool : pools_) {
        pool->used = 0;
    }
}

}  // namespace sil
