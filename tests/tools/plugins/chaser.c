/* A small whole-team plugin for the crash and resume tests (tests/tools/test_cli_plugin_crash.cpp):
 * every field robot drives at the ball and kicks it towards the goal once it holds it; the keeper
 * stands. Built twice: with CRASH_EPISODE=K and CRASH_AT_TICK=N it writes through a null pointer
 * at its N-th tick of corner episode K (whatever the threads, and whether the library stayed
 * loaded between episodes), without them (the "fixed" build) it never does. Until then both builds
 * play the same. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "agents/plugin/mslsim_plugin.h"

#define EXPORT __attribute__((visibility("default")))

typedef struct chaser {
  uint64_t episode;
  long ticks;
  double attack; /* +1 towards +y (home), -1 (away) */
  double goal_y;
  double max_speed;
} chaser;

#ifdef CRASH_AT_TICK
static volatile int* volatile nowhere;
#endif

static void tick(void* self, const mslsim_team_input* in,
                 mslsim_robot_command out[MSLSIM_ROBOTS_PER_TEAM]) {
  chaser* c = (chaser*)self;
  ++c->ticks;
#ifdef CRASH_AT_TICK
  if (c->episode == CRASH_EPISODE && c->ticks == CRASH_AT_TICK) *nowhere = 1;
#endif
  memset(out, 0, sizeof(mslsim_robot_command) * MSLSIM_ROBOTS_PER_TEAM);
  for (int i = 1; i < MSLSIM_ROBOTS_PER_TEAM; ++i) {
    const mslsim_observation* o = &in->robots[i];
    if (!o->valid || !o->ball_seen || in->last_command.kind != MSLSIM_START) continue;
    const double tx = o->has_ball ? 0.0 : o->ball_x, ty = o->has_ball ? c->goal_y : o->ball_y;
    const double heading = atan2(ty - o->y, tx - o->x);
    const double dx = tx - o->x, dy = ty - o->y, d = hypot(dx, dy);
    const double v = d > 1e-9 ? fmin(c->max_speed, 2.0 * d) / d : 0.0;
    const double cs = cos(o->theta), sn = sin(o->theta);
    out[i].vx = o->has_ball ? 0.0 : v * (cs * dx + sn * dy);
    out[i].vy = o->has_ball ? 0.0 : v * (-sn * dx + cs * dy);
    out[i].omega = 3.0 * remainder(heading - o->theta, 2.0 * M_PI);
    out[i].handler_on = 1;
    out[i].kick = o->has_ball && fabs(remainder(heading - o->theta, 2.0 * M_PI)) < 0.1;
    out[i].kick_speed = 8.0;
  }
}

static void destroy(void* self) { free(self); }

EXPORT uint32_t mslsim_plugin_abi_version(void) { return MSLSIM_PLUGIN_ABI_VERSION; }

EXPORT int mslsim_plugin_create(const mslsim_plugin_setup* s, mslsim_plugin* out) {
  chaser* c = (chaser*)calloc(1, sizeof(chaser));
  if (!c) return 1;
  c->episode = s->episode;
  c->attack = s->team == 0 ? 1.0 : -1.0;
  c->goal_y = c->attack * 0.5 * s->field_length;
  c->max_speed = 0.6 * s->max_speed;
  memset(out, 0, sizeof *out);
  out->self = c;
  out->destroy = destroy;
  out->tick = tick;
  return 0;
}
