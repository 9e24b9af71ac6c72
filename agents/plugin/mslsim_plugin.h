/* mslsim's plugin ABI (docs/plugins.md, docs/design.md §5d): a team written as a shared library,
 * in C or anything that can export C functions, named by a team file's top-level
 * "plugin": "PATH.so" (relative to the team file).
 *
 * A plugin exports two functions:
 *   uint32_t mslsim_plugin_abi_version(void);   returns MSLSIM_PLUGIN_ABI_VERSION it was built with
 *   int mslsim_plugin_create(const mslsim_plugin_setup* setup, mslsim_plugin* out);
 * mslsim_plugin_create is called once per match or corner episode for the team: it fills `out`
 * (its state in `self`, its functions) and returns 0, or non-zero to refuse (the run then fails
 * naming the team). Any function pointer left NULL keeps that part of the built-in stack:
 *   - tick != NULL: the plugin drives the whole team (every robot's drive, kick and handler);
 *   - choose_corner != NULL: the plugin chooses the corner play (push or pass) where the built-in
 *     skill selector would (the corner benchmark's auto strategy; forced strategies stay pinned).
 * Calls for one match come from one thread; several matches may run at once on other threads,
 * each with its own `self`. Everything is in SI units, global frame (docs/design.md §2): origin
 * at the centre spot, +y towards the away team's goal, angles counter-clockwise from +x.
 * Commands are in the robot's frame (x forward to the ball-handler mouth, y left). A command
 * that is not finite or exceeds the robot's limits is clamped, and the run's log gets a
 * "plugin_clamp" event naming the team and the robot. Determinism: given the seed in the setup,
 * a plugin that is a function of its inputs gives identical results for any thread count. */
#ifndef MSLSIM_PLUGIN_H
#define MSLSIM_PLUGIN_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define MSLSIM_PLUGIN_ABI_VERSION 1u
#define MSLSIM_ROBOTS_PER_TEAM 5
#define MSLSIM_MAX_SEEN_ROBOTS 16

/* Given once, at mslsim_plugin_create. */
typedef struct mslsim_plugin_setup {
  uint32_t abi_version;             /* MSLSIM_PLUGIN_ABI_VERSION of mslsim */
  int32_t team;                     /* 0 home (defends y < 0), 1 away (defends y > 0) */
  uint64_t seed;                    /* the match's or the corner episode's seed */
  uint64_t episode;                 /* the corner episode (0 in a match) */
  double field_length, field_width; /* m, between the outer lines */
  double goal_width;                /* m */
  double penalty_area_depth, penalty_area_width; /* m */
  double max_speed, max_omega; /* m/s, rad/s: the robots' limits (commands are clamped) */
  double max_kick_speed;       /* m/s */
  double strategy_hz;          /* how often tick is called (agents.rates.strategy_hz) */
} mslsim_plugin_setup;

/* One robot in a vision frame (an opponent's theta is not observed: 0). */
typedef struct mslsim_seen_robot {
  int32_t team; /* 0 home, 1 away */
  int32_t id;
  double x, y, theta;
} mslsim_seen_robot;

/* What one own robot perceives (noisy, delayed), as of its last vision frame. */
typedef struct mslsim_observation {
  int32_t id;                        /* 1..5 */
  int32_t fresh;                     /* 1: a frame has been received since the last tick */
  int32_t valid;                     /* 0: no frame yet (or the robot is off the field) */
  double t_capture;                  /* s */
  double x, y, theta, vx, vy, omega; /* own pose and velocity */
  int32_t has_ball;
  int32_t ball_seen;
  double ball_x, ball_y, ball_z;
  int32_t seen_count;
  mslsim_seen_robot seen[MSLSIM_MAX_SEEN_ROBOTS];
} mslsim_observation;

/* What each own robot would share with its team-mates (the team packets): its own pose and its
 * ball belief, as of its last frame. */
typedef struct mslsim_team_packet {
  int32_t id;
  int32_t valid;
  double x, y, theta;
  int32_t has_ball;
  int32_t ball_seen;
  double ball_x, ball_y;
} mslsim_team_packet;

/* The referee's last command (RefBox names). */
enum mslsim_refbox_kind {
  MSLSIM_STOP = 0,
  MSLSIM_START,
  MSLSIM_KICKOFF,
  MSLSIM_FREEKICK,
  MSLSIM_GOALKICK,
  MSLSIM_THROWIN,
  MSLSIM_CORNER,
  MSLSIM_PENALTY,
  MSLSIM_DROP_BALL,
  MSLSIM_GOAL,
  MSLSIM_FIRST_HALF,
  MSLSIM_HALF_TIME,
  MSLSIM_SECOND_HALF,
  MSLSIM_END_GAME
};
typedef struct mslsim_refbox {
  int32_t kind;          /* enum mslsim_refbox_kind */
  int32_t team;          /* the set piece's team: 0 home, 1 away, -1 none */
  double ball_x, ball_y; /* where the referee placed the ball */
  double t;              /* s */
} mslsim_refbox;

/* Everything tick is given. */
typedef struct mslsim_team_input {
  double t;                                          /* s, simulated */
  mslsim_refbox last_command;                        /* kind MSLSIM_STOP, t < 0 before the first */
  mslsim_observation robots[MSLSIM_ROBOTS_PER_TEAM]; /* index id - 1 */
  mslsim_team_packet packets[MSLSIM_ROBOTS_PER_TEAM];
} mslsim_team_input;

/* One robot's command, robot frame. */
typedef struct mslsim_robot_command {
  double vx, vy, omega;  /* m/s forward, m/s left, rad/s */
  int32_t handler_on;    /* ball handler active (captures and holds) */
  int32_t kick;          /* 1: fire once the ball is in the mouth */
  double kick_speed;     /* m/s */
  double kick_lob_angle; /* rad above the floor; 0 flat */
} mslsim_robot_command;

/* The corner play's decision as the built-in stack made it (what the Python selector is given). */
typedef struct mslsim_corner_decision {
  double t;                 /* s */
  int32_t at_setup;         /* 1: before START, 0: at the taker */
  int32_t free_choice_push; /* the built-in skill selector's choice: 1 push, 0 pass */
  double push_rank, pass_rank, push_soft, pass_soft; /* [0, 1] */
  int32_t push_failed; /* the push's failed hard condition (0: none) */
  int32_t episode;
  uint64_t seed; /* the episode's noise seed */
} mslsim_corner_decision;

typedef struct mslsim_plugin {
  void* self;
  void (*destroy)(void* self);                                 /* may be NULL */
  void (*on_refbox)(void* self, const mslsim_refbox* command); /* may be NULL */
  void (*tick)(void* self, const mslsim_team_input* in,
               mslsim_robot_command out[MSLSIM_ROBOTS_PER_TEAM]);
  int32_t (*choose_corner)(void* self, const mslsim_corner_decision* decision); /* 1 push, 0 pass */
} mslsim_plugin;

typedef uint32_t (*mslsim_plugin_abi_version_fn)(void);
typedef int (*mslsim_plugin_create_fn)(const mslsim_plugin_setup* setup, mslsim_plugin* out);

#ifdef __cplusplus
}
#endif

#endif /* MSLSIM_PLUGIN_H */
