#pragma once
// Internal: whether this build replaces Ipopt's timing clocks (ipopt_clock.cpp).

namespace gaitcycle::detail {

/// True when ipopt_clock.cpp's CpuTime/SysTime are built in (GAITCYCLE_IPOPT_WALL_CLOCK);
/// calling it also keeps that object in a static link.
bool ipopt_clock_replaced();

}  // namespace gaitcycle::detail
