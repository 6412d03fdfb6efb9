// The guidance methods of libdock's table of the laws: see sil/vehicle/methods.hpp.
#include "sil/vehicle/methods.hpp"

#include <stdexcept>

#include "libdock/dock_law.h"  // C header with its own extern "C" guard

namespace sil {

std::string method_name(int method_id) {
    const char* name = nullptr;
    if (dock_method_name(static_cast<dock_method_t>(method_id), &name) != DOCK_OK || name == nullptr) {
        throw std::invalid_argument("unknown method id " + std::to_string(method_id) + " (valid: 1..7)");
    }
    return name;
}

int method_id(const std::string& name) {
    dock_method_t m{};
    if (dock_method_from_name(name.c_str(), &m) != DOCK_OK) {
        // The valid names from libdock's table of the laws (DOCK_LAWS), in id order.
        std::string valid;
        for (int id = DOCK_METHOD_FIRST; id <= DOCK_METHOD_LAST; ++id) {
            valid += (valid.empty() ? "" : " ") + method_name(id);
        }
        throw std::invalid_argument("unknown method '" + name + "' (valid: " + valid + ")");
    }
    return static_cast<int>(m);
}

}  // namespace sil
