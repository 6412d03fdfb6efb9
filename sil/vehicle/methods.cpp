// The guidance methods of libdock's table of the laws: see sil/vehicle/methods.hpp.
#include "sil/vehicle/methods.hpp"

#include <stdexcept>

#include "libdock/dock_law.h"  // C header with its own extern "C" guard

namespace sil {

int method_count() { return DOCK_METHOD_COUNT; }

std::string method_id_range() { return std::to_string(DOCK_METHOD_FIRST) + ".." + std::to_string(DOCK_METHOD_LAST); }

std::string method_name(int method_id) {
    if (method_id == kHoldMethodId) return kHoldMethodName;
    const char* name = nullptr;
    if (dock_method_name(static_cast<dock_method_t>(method_id), &name) != DOCK_OK || name == nullptr) {
        throw std::invalid_argument("unknown method id " + std::to_string(method_id) + " (valid: " + method_id_range() +
                                    ")");
    }
    return name;
}

std::string method_names(const std::string& sep) {
    std::string all;
    for (int id = DOCK_METHOD_FIRST; id <= DOCK_METHOD_LAST; ++id) {
        all += (all.empty() ? "" : sep) + method_name(id);
    }
    return all;
}

int method_id(const std::string& name) {
    if (name == kHoldMethodName) return kHoldMethodId;
    dock_method_t m{};
    if (dock_method_from_name(name.c_str(), &m) != DOCK_OK) {
        // The valid names from libdock's table of the laws (DOCK_LAWS), in id order.
        throw std::invalid_argument("unknown method '" + name + "' (valid: " + method_names() + ")");
    }
    return static_cast<int>(m);
}

}  // namespace sil
