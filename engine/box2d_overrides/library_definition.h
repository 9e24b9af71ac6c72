// The library's own definition of a Box2D function this program overrides (time_of_impact.h,
// collide.h): the next definition after the program's in the dynamic linker's order,
// libbox2d's. An override calls it whenever its shortcut cannot decide.
#pragma once

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace mslsim::engine {

// `name` is the function's mangled symbol; F its pointer type. Aborts if libbox2d has none.
template <typename F>
F box2d_library_definition(const char* name) {
  void* p = dlsym(RTLD_NEXT, name);
  if (p == nullptr) {
    std::fprintf(stderr, "mslsim: libbox2d's %s not found under the override\n", name);
    std::abort();
  }
  F f = nullptr;
  std::memcpy(&f, &p, sizeof f);  // an object pointer to a function pointer, without a cast
  return f;
}

}  // namespace mslsim::engine
