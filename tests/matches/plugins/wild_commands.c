/* A plugin whose commands are out of range: robot 2 drives NaN forward, robot 3 turns at 100
 * rad/s and kicks at 1000 m/s, the rest stand still (tests/matches/test_plugin_team.cpp). */
#include <math.h>
#include <string.h>

#include "agents/plugin/mslsim_plugin.h"

static int ticks;
static void tick(void* self, const mslsim_team_input* in,
                 mslsim_robot_command out[MSLSIM_ROBOTS_PER_TEAM]) {
  (void)self;
  (void)in;
  ++ticks;
  memset(out, 0, sizeof(mslsim_robot_command) * MSLSIM_ROBOTS_PER_TEAM);
  out[1].vx = NAN;
  out[2].omega = 100.0;
  out[2].kick_speed = 1000.0;
}

__attribute__((visibility("default"))) uint32_t mslsim_plugin_abi_version(void) {
  return MSLSIM_PLUGIN_ABI_VERSION;
}
__attribute__((visibility("default"))) int mslsim_plugin_create(const mslsim_plugin_setup* s,
                                                                mslsim_plugin* out) {
  (void)s;
  memset(out, 0, sizeof *out);
  out->tick = tick;
  return 0;
}
