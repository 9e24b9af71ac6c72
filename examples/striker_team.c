/* striker_team: a whole team written from scratch against mslsim's plugin ABI
 * (agents/plugin/mslsim_plugin.h, docs/plugins.md). Simple but complete:
 *   - robot 1 keeps goal: on a line just ahead of its goal, level with the ball, facing it;
 *   - of robots 2..5 the one nearest the ball attacks: it comes at the ball from behind, takes it
 *     with its handler, turns to the goal and shoots once in range (dribbling towards it before);
 *   - the others hold a defensive spot and two wing spots;
 *   - set pieces: still at STOP; at an opponent's restart everyone keeps its distance from the
 *     ball; at an own restart the nearest robot takes it and passes to a team-mate on the wing
 *     the seed picks, who then plays on.
 * Every tunable number is a named constant below. Build: see examples/CMakeLists.txt. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "agents/plugin/mslsim_plugin.h"

#if defined(__GNUC__)
#define EXPORT __attribute__((visibility("default")))
#else
#define EXPORT
#endif

static const double kKeeperLine = 0.5;      /* m ahead of the own goal line */
static const double kRestartDistance = 3.2; /* m from the ball at an opponent's restart (rule: 3) */
static const double kBehindBall = 0.45;     /* m behind the ball, lining up to take it */
static const double kShootRange = 9.0;    /* m to the goal's centre: a shot; further, a long ball */
static const double kAimTolerance = 0.08; /* rad: shoot or pass when facing the aim this well */
static const double kShotSpeed = 9.0;     /* m/s */
static const double kPassSpeed = 5.0;     /* m/s */
static const double kPositionGain = 2.0;  /* 1/s: velocity per metre of position error */
static const double kTurnGain = 4.0;      /* 1/s: omega per radian of heading error */
static const double kDribbleSpeed = 1.0;  /* m/s with the ball */
static const double kRestartPlayedAfter = 3.0; /* s after START: an own restart is over */

typedef struct team {
  mslsim_plugin_setup setup;
  double attack; /* +1: towards +y (home), -1 (away) */
  double wing;   /* +1 or -1: the side the seed picks for restart passes */
  mslsim_refbox command;
  int set_piece; /* the last set piece's kind (MSLSIM_STOP: none since the last START) */
  int set_piece_team;
  double start_t;         /* s: the last START */
  int set_piece_at_start; /* the set piece that START started */
  int set_piece_team_at_start;
  int taker;        /* an own restart's taker (robot index), -1 none */
  int taker_kicked; /* it has kicked: it may not touch the ball again before another robot */
} team;

static double wrap(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

/* Drive towards (x, y) facing `heading`: a proportional step in the robot's frame. */
static mslsim_robot_command go(const team* t, const mslsim_observation* o, double x, double y,
                               double heading) {
  mslsim_robot_command c;
  memset(&c, 0, sizeof c);
  const double gx = kPositionGain * (x - o->x), gy = kPositionGain * (y - o->y);
  const double cs = cos(o->theta), sn = sin(o->theta);
  c.vx = cs * gx + sn * gy;
  c.vy = -sn * gx + cs * gy;
  const double v = hypot(c.vx, c.vy);
  if (v > t->setup.max_speed) {
    c.vx *= t->setup.max_speed / v;
    c.vy *= t->setup.max_speed / v;
  }
  c.omega = kTurnGain * wrap(heading - o->theta);
  if (fabs(c.omega) > t->setup.max_omega) c.omega = copysign(t->setup.max_omega, c.omega);
  c.handler_on = 1;
  return c;
}

static double goal_y(const team* t) { return t->attack * 0.5 * t->setup.field_length; }

/* The ball as the team believes it: the freshest robot that sees it. */
static int ball_of(const mslsim_team_input* in, double* bx, double* by) {
  double best = -1.0;
  for (int i = 0; i < MSLSIM_ROBOTS_PER_TEAM; ++i) {
    const mslsim_observation* o = &in->robots[i];
    if (o->valid && o->ball_seen && o->t_capture > best) {
      best = o->t_capture;
      *bx = o->ball_x;
      *by = o->ball_y;
    }
  }
  return best >= 0.0;
}

/* Take the ball and carry it to `aim`, kicking at `speed` once facing it (and, for a shot, in
 * range). */
static mslsim_robot_command play_ball(const team* t, const mslsim_observation* o, double bx,
                                      double by, double ax, double ay, double speed, int shot) {
  const double to_aim = atan2(ay - by, ax - bx);
  if (!o->has_ball) {
    /* Behind the ball on the aim's line, then onto it. */
    const double d = hypot(bx - o->x, by - o->y);
    const double back = d > 2 * kBehindBall ? kBehindBall : 0.0;
    return go(t, o, bx - back * cos(to_aim), by - back * sin(to_aim), atan2(by - o->y, bx - o->x));
  }
  const double facing = atan2(ay - o->y, ax - o->x);
  mslsim_robot_command c = go(t, o, o->x, o->y, facing);
  const double range = hypot(ax - o->x, ay - o->y);
  if (fabs(wrap(facing - o->theta)) < kAimTolerance) {
    /* Facing the aim: kick (out of shooting range a long ball towards the goal, rather than a
     * dribble the rules would cut short). */
    c.kick = 1;
    c.kick_speed = shot && range >= kShootRange ? kPassSpeed : speed;
  } else if (shot) {
    c.vx = kDribbleSpeed * 0.2; /* turning with the ball: creep forward, keep it */
  }
  return c;
}

static void tick(void* self, const mslsim_team_input* in,
                 mslsim_robot_command out[MSLSIM_ROBOTS_PER_TEAM]) {
  team* t = (team*)self;
  memset(out, 0, sizeof(mslsim_robot_command) * MSLSIM_ROBOTS_PER_TEAM);
  const int kind = t->command.kind;
  if (kind == MSLSIM_STOP || kind == MSLSIM_HALF_TIME || kind == MSLSIM_END_GAME ||
      kind == MSLSIM_GOAL || t->command.t < 0)
    return; /* standing still */
  double bx = 0.0, by = 0.0;
  const int seen = ball_of(in, &bx, &by);
  const int ours = t->setup.team;
  const int positioning = kind != MSLSIM_START; /* a set piece called, START not yet */
  const int own_restart = (positioning ? t->command.team : t->set_piece_team_at_start) == ours;
  const int restart_on = positioning || (t->set_piece_at_start != MSLSIM_STOP &&
                                         in->t - t->start_t < kRestartPlayedAfter);
  const double gy = goal_y(t);

  /* The keeper. */
  const double half_goal = 0.5 * t->setup.goal_width;
  const double kx = seen ? fmax(-half_goal, fmin(half_goal, bx)) : 0.0;
  const mslsim_observation* keeper = &in->robots[0];
  if (keeper->valid)
    out[0] =
        go(t, keeper, kx, -gy + t->attack * kKeeperLine, atan2(by - keeper->y, bx - keeper->x));

  /* The field robots: the nearest to the ball plays it (or takes the restart). An own restart's
   * taker that has kicked leaves the ball to the others until the restart is over (no double
   * touch). */
  if (!restart_on || !own_restart) {
    t->taker = -1;
    t->taker_kicked = 0;
  }
  int nearest = -1;
  double nearest_d = 1e300;
  for (int i = 1; i < MSLSIM_ROBOTS_PER_TEAM; ++i) {
    const mslsim_observation* o = &in->robots[i];
    if (!o->valid || !seen) continue;
    if (i == t->taker && t->taker_kicked) continue;
    const double d = hypot(bx - o->x, by - o->y);
    if (d < nearest_d) {
      nearest_d = d;
      nearest = i;
    }
  }
  const double spots[3][2] = {
      {0.0, -0.25}, {1.0, 0.15}, {-1.0, 0.15}}; /* x, y as fractions of the half-field */
  int spot = 0;
  int receiver = -1;
  for (int i = 1; i < MSLSIM_ROBOTS_PER_TEAM; ++i) {
    const mslsim_observation* o = &in->robots[i];
    if (!o->valid) continue;
    if (i == nearest && (!restart_on || own_restart)) {
      if (restart_on && own_restart) {
        /* Pass to the wing team-mate. */
        const double rx = t->wing * 0.5 * t->setup.field_width * 0.5, ry = by + t->attack * 2.0;
        if (positioning) {
          const double aim = atan2(ry - by, rx - bx); /* behind the ball on the pass's line */
          out[i] = go(t, o, bx - kBehindBall * cos(aim), by - kBehindBall * sin(aim), aim);
        } else {
          t->taker = i;
          out[i] = play_ball(t, o, bx, by, rx, ry, kPassSpeed, 0);
          if (out[i].kick) t->taker_kicked = 1;
        }
      } else {
        out[i] = play_ball(t, o, bx, by, 0.0, gy, kShotSpeed, 1);
      }
      continue;
    }
    double sx = spots[spot % 3][0] * 0.5 * t->setup.field_width * 0.6;
    double sy = spots[spot % 3][1] * t->setup.field_length * t->attack;
    if (restart_on && own_restart && receiver < 0 && spot > 0) {
      receiver = i;
      sx = t->wing * 0.5 * t->setup.field_width * 0.5;
      sy = by + t->attack * 2.0;
    }
    ++spot;
    if (restart_on && !own_restart && seen) {
      /* Keep the distance: pushed out of the circle around the ball. */
      const double dx = sx - bx, dy = sy - by, d = hypot(dx, dy);
      if (d < kRestartDistance) {
        const double k = d > 1e-6 ? kRestartDistance / d : 0.0;
        sx = bx + (d > 1e-6 ? dx * k : 0.0);
        sy = by + (d > 1e-6 ? dy * k : -t->attack * kRestartDistance);
      }
    }
    out[i] = go(t, o, sx, sy, seen ? atan2(by - o->y, bx - o->x) : o->theta);
  }
  /* At an opponent's restart the nearest robot keeps its distance too. */
  if (restart_on && !own_restart && nearest > 0) {
    const mslsim_observation* o = &in->robots[nearest];
    const double dx = o->x - bx, dy = o->y - by, d = hypot(dx, dy);
    if (d < kRestartDistance && d > 1e-6)
      out[nearest] =
          go(t, o, bx + dx * kRestartDistance / d, by + dy * kRestartDistance / d, atan2(-dy, -dx));
    else
      out[nearest] = go(t, o, o->x, o->y, atan2(-dy, -dx));
  }
}

static void on_refbox(void* self, const mslsim_refbox* c) {
  team* t = (team*)self;
  if (c->kind == MSLSIM_START) {
    t->start_t = c->t;
    t->set_piece_at_start = t->set_piece;
    t->set_piece_team_at_start = t->set_piece_team;
    t->set_piece = MSLSIM_STOP;
  } else if (c->kind != MSLSIM_STOP) {
    t->set_piece = c->kind;
    t->set_piece_team = c->team;
  }
  t->command = *c;
}

static void destroy(void* self) { free(self); }

EXPORT uint32_t mslsim_plugin_abi_version(void) { return MSLSIM_PLUGIN_ABI_VERSION; }

EXPORT int mslsim_plugin_create(const mslsim_plugin_setup* setup, mslsim_plugin* out) {
  team* t = (team*)calloc(1, sizeof(team));
  if (!t) return 1;
  t->setup = *setup;
  t->attack = setup->team == 0 ? 1.0 : -1.0;
  /* The seed picks the wing (a plugin's randomness comes from the seed it is given). */
  t->wing = ((setup->seed * 6364136223846793005ull + 1442695040888963407ull) >> 63) ? 1.0 : -1.0;
  t->command.kind = MSLSIM_STOP;
  t->command.t = -1.0;
  t->set_piece = MSLSIM_STOP;
  t->set_piece_at_start = MSLSIM_STOP;
  t->set_piece_team = -1;
  t->taker = -1;
  out->self = t;
  out->destroy = destroy;
  out->on_refbox = on_refbox;
  out->tick = tick;
  out->choose_corner = NULL;
  return 0;
}
