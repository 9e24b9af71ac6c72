/* A plugin built for another ABI version: refused at load (tests/matches/test_plugin_team.cpp). */
#include "agents/plugin/mslsim_plugin.h"

__attribute__((visibility("default"))) uint32_t mslsim_plugin_abi_version(void) {
  return MSLSIM_PLUGIN_ABI_VERSION + 98u;
}
__attribute__((visibility("default"))) int mslsim_plugin_create(const mslsim_plugin_setup* s,
                                                                mslsim_plugin* out) {
  (void)s;
  (void)out;
  return 1;
}
