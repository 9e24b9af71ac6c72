/* corner_selector: a plugin that replaces one part of the built-in stack only, the corner play's
 * choice (push or pass; docs/plugins.md). Everything else is the team it extends. The rule: push
 * when the push ranks at least kPushMargin of the pass's ranking, else pass. */
#include <stddef.h>

#include "agents/plugin/mslsim_plugin.h"

#if defined(__GNUC__)
#define EXPORT __attribute__((visibility("default")))
#else
#define EXPORT
#endif

static const double kPushMargin = 0.8;

static int32_t choose_corner(void* self, const mslsim_corner_decision* d) {
  (void)self;
  return d->push_rank > 0.0 && d->push_rank >= kPushMargin * d->pass_rank;
}

EXPORT uint32_t mslsim_plugin_abi_version(void) { return MSLSIM_PLUGIN_ABI_VERSION; }

EXPORT int mslsim_plugin_create(const mslsim_plugin_setup* setup, mslsim_plugin* out) {
  (void)setup;
  out->self = NULL;
  out->destroy = NULL;
  out->on_refbox = NULL;
  out->tick = NULL;
  out->choose_corner = choose_corner;
  return 0;
}
