/* striker_team: a whole team written from scratch against mslsim's plugin ABI
 * (agents/plugin/mslsim_plugin.h, docs/plugins.md). Simple, and it plays:
 *   - robot 1 keeps goal: on its goal line, level with where the ball will cross it (the ball's
 *     track from the team's last two sightings), facing the ball;
 *   - of robots 2..5 the one nearest the ball is the attacker: it comes at the ball from behind
 *     (on the side away from the goal), takes it with its handler, turns to the goal and shoots
 *     at the corner of the goal whose lane is widest, once it is in range and the lane is open;
 *     it dribbles towards the goal before, at most as far as the rules allow;
 *   - the two others nearest the own goal are defenders, each marking one opponent (the two
 *     nearest the own goal), standing between it and the goal centre; the last one waits ahead
 *     of the ball for a loose ball;
 *   - set pieces: at STOP everyone stands; at an opponent's restart everyone keeps its distance
 *     from the ball; at an own restart the nearest robot takes it and passes to a team-mate placed
 *     towards the goal, who plays on; at kick-off everyone stays in its own half.
 * Every tunable number is a named constant below; all in SI units, global frame
 * (docs/design.md §2). Build: see examples/CMakeLists.txt. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "agents/plugin/mslsim_plugin.h"

#if defined(__GNUC__)
#define EXPORT __attribute__((visibility("default")))
#else
#define EXPORT
#endif

static const double kKeeperLine = 0.3;        /* m ahead of the own goal line */
static const double kKeeperArc = 0.8;         /* m from the goal's centre: the keeper's arc */
static const double kShotSpeedMin = 1.0;      /* m/s towards the goal: a shot to meet on the line */
static const double kKeeperPostMargin = 0.25; /* m inside the posts: the keeper's reach */
static const double kRestartDistance = 3.3; /* m from the ball at an opponent's restart (rule: 3) */
static const double kDropDistance = 1.3;    /* m at a dropped ball (rule: 1) */
static const double kBehindBall = 0.5;      /* m behind the ball, lining up to take it */
static const double kLinedUp = 0.6;         /* rad: within this of the aim line, go for the ball */
static const double kCloseIn = 1.0;         /* m: this near, go for the ball whatever the side */
static const double kTakeSpeed = 1.5;       /* m/s onto the ball (the handler takes under 3) */
static const double kTurnFirst = 0.7;       /* m: this near the ball, face it before driving on */
static const double kMouthAngle = 0.3;      /* rad: facing the ball this well (the mouth: 0.35) */
static const double kShootRange = 9.0;      /* m to the goal line: shoot when the lane is open */
static const double kLaneClear = 0.45;      /* m: no opponent nearer the shot's line than this */
static const double kAimTolerance = 0.07;   /* rad: kick when facing the aim this well */
static const double kShotSpeed = 9.5;       /* m/s */
static const double kPassSpeed = 4.0;       /* m/s: an own restart's pass */
static const double kMaxDribble = 2.0;      /* m from where the ball was taken (rule: 3) */
static const double kDribbleSpeed = 1.2;    /* m/s forward with the ball */
static const double kMarkGap = 0.9;         /* m from the marked opponent towards the own goal */
static const double kSafeSpeed = 0.7;       /* m/s near an opponent (charging above 1.5) */
static const double kNear = 0.8;            /* m between centres: robots about to touch */
static const double kBrake = 2.5;           /* m/s^2 the team plans to brake at */
static const double kPositionGain = 2.5;    /* 1/s: velocity per metre of position error */
static const double kTurnGain = 4.0;        /* 1/s: omega per radian of heading error */
static const double kRestartOver = 4.0;     /* s after START: an own restart is over */
static const double kReceiverAhead = 2.5;   /* m from the ball towards the goal: the receiver */
static const double kBallTrackMin = 0.05;   /* s between sightings to estimate the ball's speed */

typedef struct team {
  mslsim_plugin_setup setup;
  double attack; /* +1: towards +y (home), -1 (away) */
  mslsim_refbox command;
  int set_piece; /* the set piece called, until START (MSLSIM_STOP: none) */
  int set_piece_team;
  int restart_kind; /* the set piece the last START started, and whose it was */
  int restart_team;
  double start_t;
  int taker;                     /* an own restart's taker (index), -1 none */
  int taker_kicked;              /* it has kicked: it may not touch the ball again first */
  double ball_t, ball_x, ball_y; /* the last sighting */
  double ball_vx, ball_vy;       /* estimated from the last two */
  int holder;                    /* the robot holding the ball (index), -1 none */
  double catch_x, catch_y;       /* where it took it */
} team;

static double wrap(double a) { return remainder(a, 2.0 * M_PI); }
static double clampd(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

/* Drive towards (x, y) facing `heading`, at most `vmax`: a proportional step in the robot's
 * frame. */
static mslsim_robot_command go(const team* t, const mslsim_observation* o, double x, double y,
                               double heading, double vmax) {
  mslsim_robot_command c;
  memset(&c, 0, sizeof c);
  double gx = kPositionGain * (x - o->x), gy = kPositionGain * (y - o->y);
  const double v = hypot(gx, gy), cap = fmin(vmax, t->setup.max_speed);
  if (v > cap) {
    gx *= cap / v;
    gy *= cap / v;
  }
  const double cs = cos(o->theta), sn = sin(o->theta);
  c.vx = cs * gx + sn * gy;
  c.vy = -sn * gx + cs * gy;
  c.omega = clampd(kTurnGain * wrap(heading - o->theta), -t->setup.max_omega, t->setup.max_omega);
  c.handler_on = 1;
  return c;
}

/* The opponents this robot sees. */
static int opponents(const team* t, const mslsim_observation* o, double xy[][2]) {
  int n = 0;
  for (int k = 0; k < o->seen_count; ++k)
    if (o->seen[k].team != t->setup.team) {
      xy[n][0] = o->seen[k].x;
      xy[n][1] = o->seen[k].y;
      ++n;
    }
  return n;
}

/* The speed to drive at: one that can still brake to kSafeSpeed before the nearest opponent
 * (charging is a collision closing faster than 1.5 m/s). */
static double safe_speed(const team* t, const mslsim_observation* o) {
  double opp[MSLSIM_MAX_SEEN_ROBOTS][2];
  const int n = opponents(t, o, opp);
  double gap = 1e300;
  for (int k = 0; k < n; ++k) gap = fmin(gap, hypot(opp[k][0] - o->x, opp[k][1] - o->y) - kNear);
  return fmin(t->setup.max_speed, kSafeSpeed + sqrt(2.0 * kBrake * fmax(0.0, gap)));
}

/* How far the nearest opponent is from the segment from (ax, ay) to (bx, by). */
static double lane_clearance(const team* t, const mslsim_observation* o, double ax, double ay,
                             double bx, double by) {
  double opp[MSLSIM_MAX_SEEN_ROBOTS][2];
  const int n = opponents(t, o, opp);
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  double best = 1e300;
  for (int k = 0; k < n; ++k) {
    const double s =
        len2 > 0 ? clampd(((opp[k][0] - ax) * dx + (opp[k][1] - ay) * dy) / len2, 0, 1) : 0;
    best = fmin(best, hypot(opp[k][0] - ax - s * dx, opp[k][1] - ay - s * dy));
  }
  return best;
}

/* The shot's aim: the left or right part of the goal, or its centre, whichever lane is widest. */
static double aim_x(const team* t, const mslsim_observation* o, double gy, double* clearance) {
  const double inner = 0.5 * t->setup.goal_width - kKeeperPostMargin;
  const double aims[3] = {-inner, 0.0, inner};
  double best_x = 0.0;
  *clearance = -1.0;
  for (int k = 0; k < 3; ++k) {
    const double c = lane_clearance(t, o, o->x, o->y, aims[k], gy);
    if (c > *clearance) {
      *clearance = c;
      best_x = aims[k];
    }
  }
  return best_x;
}

/* The attacker: take the ball from behind, turn to the aim, shoot (or pass, at a restart). */
static mslsim_robot_command attack_ball(team* t, int i, const mslsim_observation* o, double bx,
                                        double by, int restart_pass, double rx, double ry) {
  const double gy = t->attack * 0.5 * t->setup.field_length;
  double clearance = 0.0;
  const double ax = restart_pass ? rx : aim_x(t, o, gy, &clearance);
  const double ay = restart_pass ? ry : gy;
  if (!o->has_ball) {
    if (t->holder == i) t->holder = -1;
    const double to_aim = atan2(ay - by, ax - bx);
    const double from_behind = wrap(atan2(by - o->y, bx - o->x) - to_aim);
    const double d = hypot(bx - o->x, by - o->y);
    /* Lined up behind the ball: onto it; otherwise round to the point behind it first. */
    const int lined_up = fabs(from_behind) < kLinedUp || d < kCloseIn;
    const double back = lined_up ? 0.0 : kBehindBall;
    const double speed = d < kCloseIn ? fmin(kTakeSpeed, safe_speed(t, o)) : safe_speed(t, o);
    const double face = atan2(by - o->y, bx - o->x);
    /* At the ball but not facing it: turn first (the mouth takes it, the housing knocks it). */
    if (d < kTurnFirst && fabs(wrap(face - o->theta)) > kMouthAngle)
      return go(t, o, o->x, o->y, face, 0.0);
    return go(t, o, bx - back * cos(to_aim), by - back * sin(to_aim), face, speed);
  }
  if (t->holder != i) {
    t->holder = i;
    t->catch_x = o->x;
    t->catch_y = o->y;
  }
  const double facing = atan2(ay - o->y, ax - o->x);
  const double error = fabs(wrap(facing - o->theta));
  const double dribbled = hypot(o->x - t->catch_x, o->y - t->catch_y);
  const double to_goal_line = fabs(gy - o->y);
  /* Dribble towards the goal while turning (never standing still with the ball), up to the
   * rules' distance. */
  double tx = o->x, ty = o->y;
  if (!restart_pass && dribbled < kMaxDribble) {
    tx = o->x + kDribbleSpeed * cos(facing);
    ty = o->y + kDribbleSpeed * sin(facing);
  }
  mslsim_robot_command c = go(t, o, tx, ty, facing, kDribbleSpeed);
  const int in_range = to_goal_line < kShootRange;
  const int must_release = dribbled >= kMaxDribble || safe_speed(t, o) < kSafeSpeed + 1.0;
  const int lane_open = clearance >= kLaneClear;
  if (error < kAimTolerance && (restart_pass || must_release || (in_range && lane_open))) {
    c.kick = 1;
    c.kick_speed = restart_pass ? kPassSpeed : kShotSpeed;
  }
  return c;
}

/* Where a robot away from the ball stands: marking an opponent, or waiting ahead of the ball. */
static void mark_spot(const team* t, double ox, double oy, double* x, double* y) {
  const double gx = 0.0, gy = -t->attack * 0.5 * t->setup.field_length;
  const double dx = gx - ox, dy = gy - oy, d = hypot(dx, dy);
  *x = d > 1e-6 ? ox + kMarkGap * dx / d : ox;
  *y = d > 1e-6 ? oy + kMarkGap * dy / d : oy;
}

/* A spot moved out of the own penalty area (one field robot in it at most: the attacker's). */
static void out_of_own_area(const team* t, double* x, double* y) {
  const double area_y = 0.5 * t->setup.field_length - t->setup.penalty_area_depth - 0.4;
  if (fabs(*x) < 0.5 * t->setup.penalty_area_width + 0.4 && *y * -t->attack > area_y)
    *y = -t->attack * area_y;
}

/* A spot moved out of the circle of radius r around the ball (and, at a kick-off, into the own
 * half). */
static void keep_away(const team* t, double bx, double by, double r, int own_half, double* x,
                      double* y) {
  const double dx = *x - bx, dy = *y - by, d = hypot(dx, dy);
  if (d < r) {
    *x = d > 1e-6 ? bx + dx * r / d : bx;
    *y = d > 1e-6 ? by + dy * r / d : by - t->attack * r;
  }
  if (own_half && *y * t->attack > -0.3) *y = -t->attack * 0.3;
  *x = clampd(*x, -0.5 * t->setup.field_width + 0.3, 0.5 * t->setup.field_width - 0.3);
  *y = clampd(*y, -0.5 * t->setup.field_length + 0.3, 0.5 * t->setup.field_length - 0.3);
}

/* The ball as the team believes it: the freshest robot that sees it; its velocity from the last
 * two such sightings. */
static int see_ball(team* t, const mslsim_team_input* in, double* bx, double* by) {
  double best = -1.0;
  for (int i = 0; i < MSLSIM_ROBOTS_PER_TEAM; ++i) {
    const mslsim_observation* o = &in->robots[i];
    if (o->valid && o->ball_seen && o->t_capture > best) {
      best = o->t_capture;
      *bx = o->ball_x;
      *by = o->ball_y;
    }
  }
  if (best < 0.0) return 0;
  if (best - t->ball_t >= kBallTrackMin) {
    const double dt = best - t->ball_t;
    t->ball_vx = dt < 1.0 ? (*bx - t->ball_x) / dt : 0.0;
    t->ball_vy = dt < 1.0 ? (*by - t->ball_y) / dt : 0.0;
    t->ball_t = best;
    t->ball_x = *bx;
    t->ball_y = *by;
  }
  return 1;
}

static void tick(void* self, const mslsim_team_input* in,
                 mslsim_robot_command out[MSLSIM_ROBOTS_PER_TEAM]) {
  team* t = (team*)self;
  memset(out, 0, sizeof(mslsim_robot_command) * MSLSIM_ROBOTS_PER_TEAM);
  const int kind = t->command.kind;
  if (kind == MSLSIM_STOP || kind == MSLSIM_HALF_TIME || kind == MSLSIM_END_GAME ||
      kind == MSLSIM_GOAL || kind == MSLSIM_FIRST_HALF || kind == MSLSIM_SECOND_HALF ||
      t->command.t < 0)
    return; /* standing still */
  double bx = 0.0, by = 0.0;
  if (!see_ball(t, in, &bx, &by)) return;
  const int us = t->setup.team;
  const int positioning = kind != MSLSIM_START; /* a set piece called, START not yet */
  const int piece = positioning ? kind : t->restart_kind;
  const int piece_team = positioning ? t->command.team : t->restart_team;
  const int restart_on = positioning || (piece != MSLSIM_STOP && in->t - t->start_t < kRestartOver);
  const int own_restart = restart_on && piece_team == us && piece != MSLSIM_DROP_BALL;
  const int their_restart = restart_on && piece_team != us && piece != MSLSIM_DROP_BALL;
  const int kickoff = restart_on && piece == MSLSIM_KICKOFF;
  const double away_r = piece == MSLSIM_DROP_BALL ? kDropDistance : kRestartDistance;
  const double own_goal_y = -t->attack * 0.5 * t->setup.field_length;
  if (!own_restart) {
    t->taker = -1;
    t->taker_kicked = 0;
  }

  /* The keeper: where the ball's track crosses the goal line when it comes at the goal, else on
   * an arc around the goal's centre, on the line to the ball (covering both posts alike). */
  const mslsim_observation* keeper = &in->robots[0];
  if (keeper->valid) {
    const double reach = 0.5 * t->setup.goal_width - kKeeperPostMargin;
    const double line_y = own_goal_y + t->attack * kKeeperLine;
    const double toward = t->ball_vy * -t->attack;
    double kx, ky;
    if (toward > kShotSpeedMin) {
      kx = clampd(bx + t->ball_vx * (fabs(line_y - by) / toward), -reach, reach);
      ky = line_y;
    } else {
      const double dx = bx, dy = by - own_goal_y, d = hypot(dx, dy);
      kx = d > 1e-6 ? kKeeperArc * dx / d : 0.0;
      ky = own_goal_y + (d > 1e-6 ? kKeeperArc * dy / d : t->attack * kKeeperArc);
      kx = clampd(kx, -reach, reach);
      if ((ky - line_y) * t->attack < 0) ky = line_y;
    }
    out[0] = go(t, keeper, kx, ky, atan2(by - keeper->y, bx - keeper->x), t->setup.max_speed);
  }

  /* The attacker: the field robot nearest the ball (not a restart's taker that has kicked). */
  int attacker = -1;
  double nearest = 1e300;
  for (int i = 1; i < MSLSIM_ROBOTS_PER_TEAM; ++i) {
    const mslsim_observation* o = &in->robots[i];
    if (!o->valid || (i == t->taker && t->taker_kicked)) continue;
    const double d = hypot(bx - o->x, by - o->y);
    if (d < nearest) {
      nearest = d;
      attacker = i;
    }
  }

  /* The opponents nearest the own goal, as the attacker sees them (or the keeper). */
  const mslsim_observation* eyes = attacker >= 0 ? &in->robots[attacker] : keeper;
  double opp[MSLSIM_MAX_SEEN_ROBOTS][2];
  const int n_opp = opponents(t, eyes, opp);
  for (int a = 0; a < n_opp; ++a) /* sorted by distance to the own goal (a few: insertion) */
    for (int b = a; b > 0 && hypot(opp[b][0], opp[b][1] - own_goal_y) <
                                 hypot(opp[b - 1][0], opp[b - 1][1] - own_goal_y);
         --b) {
      double tmp[2] = {opp[b][0], opp[b][1]};
      opp[b][0] = opp[b - 1][0];
      opp[b][1] = opp[b - 1][1];
      opp[b - 1][0] = tmp[0];
      opp[b - 1][1] = tmp[1];
    }

  /* An own restart's receiver spot: towards the goal, inside the field. */
  double rx = clampd(bx * 0.5, -0.5 * t->setup.field_width + 1.0, 0.5 * t->setup.field_width - 1.0);
  double ry = clampd(by + t->attack * kReceiverAhead, -0.5 * t->setup.field_length + 1.0,
                     0.5 * t->setup.field_length - 1.0);
  if (hypot(rx - bx, ry - by) < 2.2) rx = bx > 0 ? bx - 2.5 : bx + 2.5;

  const int taking = own_restart && !t->taker_kicked; /* the restart's pass still to come */
  int marker = 0, receiver_placed = 0;
  for (int i = 1; i < MSLSIM_ROBOTS_PER_TEAM; ++i) {
    const mslsim_observation* o = &in->robots[i];
    if (!o->valid) continue;
    const double face_ball = atan2(by - o->y, bx - o->x);
    if (i == attacker && !their_restart) {
      if (own_restart && positioning) { /* behind the ball on the pass's line */
        const double aim = atan2(ry - by, rx - bx);
        double x = bx - kBehindBall * cos(aim), y = by - kBehindBall * sin(aim);
        if (kickoff && y * t->attack > 0) y = by - t->attack * kBehindBall;
        out[i] = go(t, o, x, y, atan2(by - y, bx - x), safe_speed(t, o));
      } else if (taking) {
        t->taker = i;
        out[i] = attack_ball(t, i, o, bx, by, 1, rx, ry);
        if (out[i].kick) t->taker_kicked = 1;
      } else {
        out[i] = attack_ball(t, i, o, bx, by, 0, 0.0, 0.0);
      }
      continue;
    }
    double x, y;
    if (taking && !receiver_placed) { /* the receiver of the restart's pass */
      receiver_placed = 1;
      x = rx;
      y = ry;
    } else if (marker < 2) { /* a defender: marks the next opponent, or holds a spot */
      if (marker < n_opp) {
        mark_spot(t, opp[marker][0], opp[marker][1], &x, &y);
      } else {
        x = (marker == 0 ? -1.5 : 1.5);
        y = own_goal_y + t->attack * (t->setup.penalty_area_depth + 1.0);
      }
      ++marker;
    } else { /* the last one: ahead of the ball, for a loose ball */
      x = clampd(-0.5 * bx, -2.0, 2.0);
      y = clampd(by + t->attack * 3.0, -0.5 * t->setup.field_length + 2.0,
                 0.5 * t->setup.field_length - 2.0);
    }
    if (their_restart || kickoff || piece == MSLSIM_DROP_BALL)
      keep_away(t, bx, by, away_r, kickoff, &x, &y);
    out_of_own_area(t, &x, &y);
    out[i] = go(t, o, x, y, face_ball, safe_speed(t, o));
  }
}

static void on_refbox(void* self, const mslsim_refbox* c) {
  team* t = (team*)self;
  if (c->kind == MSLSIM_START) {
    t->start_t = c->t;
    t->restart_kind = t->set_piece;
    t->restart_team = t->set_piece_team;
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
  t->command.kind = MSLSIM_STOP;
  t->command.t = -1.0;
  t->set_piece = MSLSIM_STOP;
  t->restart_kind = MSLSIM_STOP;
  t->set_piece_team = -1;
  t->restart_team = -1;
  t->taker = -1;
  t->holder = -1;
  t->ball_t = -1e9;
  out->self = t;
  out->destroy = destroy;
  out->on_refbox = on_refbox;
  out->tick = tick;
  out->choose_corner = NULL;
  return 0;
}
