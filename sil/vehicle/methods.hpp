// The guidance methods of libdock's table of the laws (DOCK_LAWS in libdock/dock_law.h), as the
// bench names them: the one place the SIL turns a method id into its name and back.
#pragma once

#include <string>

namespace sil {

/// Method name of an id 1..7 ("pure-pursuit", ...); throws std::invalid_argument otherwise.
std::string method_name(int method_id);
/// Method id of a name (exact, case-sensitive); throws std::invalid_argument listing the valid names.
int method_id(const std::string& name);

}  // namespace sil
