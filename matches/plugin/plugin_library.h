// A plugin team's shared library (agents/plugin/mslsim_plugin.h, docs/plugins.md), opened with
// dlopen and checked: a file that exists, a shared library, with both entry points, built for
// this ABI version. Anything else is an InputError naming the team file and the plugin's path.
#pragma once

#include <memory>
#include <string>

#include "agents/plugin/mslsim_plugin.h"

namespace mslsim {

class PluginLibrary {
 public:
  // `label` names who named it ("team file 'T.json'"); InputError when it is not a plugin.
  PluginLibrary(const std::string& path, const std::string& label);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::string& path() const { return path_; }
  mslsim_plugin_create_fn create() const { return create_; }

 private:
  std::string path_;
  void* handle_ = nullptr;
  mslsim_plugin_create_fn create_ = nullptr;
};

// Opens and checks the plugin (what a team file's "plugin" does when the team is loaded).
void check_plugin(const std::string& path, const std::string& label);
std::shared_ptr<const PluginLibrary> open_plugin(const std::string& path, const std::string& label);

}  // namespace mslsim
