// The laws' parameters as settings tables (sil/base/settings.hpp): one table per method of
// libdock's table of the laws, its rows libdock's parameter descriptor rows
// (libdock/include/libdock/dock_params.h), its check libdock's own (dock_law_param_check). The one
// parser over these and the bench's other tables is sil/run/settings.hpp; the guidance adapter
// applies a run's law rows after libdock's defaults.
#pragma once

#include <vector>

#include "sil/base/settings.hpp"

namespace sil {

/// The name settings had when only the laws had tables.
using LawSetting = Setting;

/// One table per method (id = dock_method_t, name = the method's name), in id order: every row of
/// libdock's descriptor table as a float row (row 0, dt_s, is the loop's and not settable).
std::vector<SettingTable> law_setting_tables();

}  // namespace sil
