// The guidance methods of libdock's table of the laws (DOCK_LAWS in libdock/dock_law.h), as the
// bench names them: the one place the SIL turns a method id into its name and back.
#pragma once

#include <string>

namespace sil {

/// The bench's method without a law (docs/regions.md): the vehicle computer gives the low-level
/// controller the start heading and the level's speed as constant references. Not a row of
/// libdock's table and not a scored method: only the entrance-region study runs it.
constexpr int kHoldMethodId = 0;
/// Its name in run results, manifests and command lines.
constexpr const char* kHoldMethodName = "hold";

/// Number of methods: the rows of DOCK_LAWS, ids 1..method_count() (libdock's DOCK_METHOD_COUNT).
int method_count();
/// Method name of an id 1..method_count() ("pure-pursuit", ...), or "hold" for kHoldMethodId;
/// throws std::invalid_argument otherwise.
std::string method_name(int method_id);
/// Method id of a name (exact, case-sensitive; "hold" gives kHoldMethodId); throws
/// std::invalid_argument listing the valid names.
int method_id(const std::string& name);
/// Every method name in id order, joined by sep ("pure-pursuit pgcc ..."): for help texts and messages.
std::string method_names(const std::string& sep = " ");
/// "1..N" with N = method_count(): the valid ids, for messages.
std::string method_id_range();

}  // namespace sil
