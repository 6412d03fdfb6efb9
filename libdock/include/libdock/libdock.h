/**
 * @file libdock.h
 * @brief Umbrella header: every public libdock header (common types, shared modules, the guidance
 *        laws, the dispatcher, the parameter tables and the go-around supervisor).
 *        `#include <libdock/libdock.h>` and link libdock::libdock.
 */
#ifndef LIBDOCK_LIBDOCK_H
#define LIBDOCK_LIBDOCK_H

#include "libdock/alos_entry.h"
#include "libdock/cross_track.h"
#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "libdock/dock_fuzzy_tables.h"
#include "libdock/dock_hysteresis.h"
#include "libdock/dock_ilos.h"
#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/dock_pid.h"
#include "libdock/dock_types.h"
#include "libdock/fuzzy.h"
#include "libdock/go_around.h"
#include "libdock/pgcc.h"
#include "libdock/pure_pursuit.h"
#include "libdock/sideslip.h"
#include "libdock/sliding_path.h"
#include "libdock/touchdown.h"

#endif /* LIBDOCK_LIBDOCK_H */
