#pragma once
// Box2D's b2Timer, replaced by one that never reads the clock (see
// box2d_timer.cpp).

namespace terraclean::sim::detail {

/// Does nothing. Simulator calls it so that the linker keeps
/// box2d_timer.cpp, and with it the replacement, in every program and
/// module that simulates: an archive member that nothing refers to is left
/// out.
void keep_box2d_timer();

}  // namespace terraclean::sim::detail
