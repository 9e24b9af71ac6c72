// b2TimeOfImpact overridden (time_of_impact.cpp), as b2Timer is (timer.cpp): Box2D's SolveTOI calls
// it every step for each contact of a robot with a wall, post or net (a dynamic body with a
// static one; the ball never meets a robot inside Box2D; its share in README.md here), and
// reads only whether the answer is "touching" (then the contact's time of impact) or not
// (alpha 1). A robot standing beside a post or net is not touching it: when the
// shapes surely stay farther apart over the whole sweep than the library's touching distance
// (surely_never_touching), the override answers "separated" at once; otherwise it calls the
// library's own function, so SolveTOI decides exactly as before.
#pragma once

#include <box2d/b2_time_of_impact.h>

namespace mslsim::engine {

// True only if b2TimeOfImpact can not answer e_touching for `input`: one sweep stands still
// (the same centre and angle at both ends) and the other body's core shape, which always lies
// within its reach of its centre, stays on the path between its two centres; the least distance
// between the standing core (a point or a segment, else the disc round its vertices) and that
// path, less the reach, half the path and a rounding margin, exceeds the library's touching
// distance (the target plus its tolerance). False says nothing.
bool surely_never_touching(const b2TOIInput& input);

// The library's b2TimeOfImpact itself (libbox2d's definition, under the override), for tests.
void library_time_of_impact(b2TOIOutput* output, const b2TOIInput* input);

}  // namespace mslsim::engine
