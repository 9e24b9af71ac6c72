#include "matches/plugin/plugin_library.h"

#include <dlfcn.h>

#include <filesystem>

#include "matches/config/config.h"

namespace mslsim {

PluginLibrary::PluginLibrary(const std::string& path, const std::string& label) : path_(path) {
  const std::string who = label + ": plugin '" + path + "'";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(who + ": no such file");
  // A name without a slash is a file here, not a library for dlopen to search its path for.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    throw InputError(who + ": not a shared library that loads (" +
                     std::string(why ? why : "dlopen failed") + ")");
  }
  auto* abi =
      reinterpret_cast<mslsim_plugin_abi_version_fn>(dlsym(handle_, "mslsim_plugin_abi_version"));
  create_ = reinterpret_cast<mslsim_plugin_create_fn>(dlsym(handle_, "mslsim_plugin_create"));
  if (!abi || !create_) {
    dlclose(handle_);
    throw InputError(who +
                     ": not an mslsim plugin (it exports no mslsim_plugin_abi_version and "
                     "mslsim_plugin_create)");
  }
  const std::uint32_t version = abi();
  if (version != MSLSIM_PLUGIN_ABI_VERSION) {
    dlclose(handle_);
    throw InputError(who + ": built for plugin ABI version " + std::to_string(version) +
                     ", this mslsim has version " + std::to_string(MSLSIM_PLUGIN_ABI_VERSION) +
                     " (rebuild it against agents/plugin/mslsim_plugin.h)");
  }
}

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

void check_plugin(const std::string& path, const std::string& label) {
  PluginLibrary library(path, label);
}

std::shared_ptr<const PluginLibrary> open_plugin(const std::string& path,
                                                 const std::string& label) {
  return std::make_shared<const PluginLibrary>(path, label);
}

}  // namespace mslsim
