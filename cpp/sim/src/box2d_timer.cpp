// Box2D 2.4.1 times every phase of every b2World::Step with a b2Timer, which
// reads the wall clock (gettimeofday), to fill the b2Profile that
// b2World::GetProfile() returns. terraclean never reads that profile, and
// the clock reads cost about a quarter of a velocity env step (some 16 reads
// per world step, six world steps per env step), measured with perf.
//
// These definitions replace libbox2d's b2Timer for the whole process: Box2D
// calls its timer through the dynamic linker (it is an exported symbol),
// and a definition in the program, or in the module that loads libbox2d
// (terraclean._core), comes first in the lookup. The timer then always
// reads 0 ms, so b2World::GetProfile() is all zeros. Nothing else in the
// simulation depends on it: the physics is the same, bit for bit.

#include <box2d/b2_timer.h>

#include "box2d_timer.hpp"

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const { return 0.0F; }

namespace terraclean::sim::detail {

void keep_box2d_timer() {}

}  // namespace terraclean::sim::detail
