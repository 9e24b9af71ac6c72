#include <iostream>

#include "tools/commands.h"

namespace mslsim::tools {

void add_config_command(CLI::App& app) {
  auto* config = app.add_subcommand("config", "inspect the configuration");
  config->require_subcommand(1);

  auto* dump = config->add_subcommand(
      "dump", "print the fully resolved configuration as JSON (defaults, then --config, then --set)");
  auto options = std::make_shared<CommonOptions>();
  dump->add_option("--config", options->config_files, "JSON configuration file(s)")->type_name("FILE");
  dump->add_option("--set", options->sets, "override one key: dotted.key=value (repeatable)")
      ->type_name("KEY=VALUE");
  auto describe = std::make_shared<bool>(false);
  dump->add_flag("--describe", *describe,
                 "print the schema instead: every key with its default, unit, range and source");
  dump->callback([options, describe] {
    if (*describe) {
      nlohmann::json out = nlohmann::json::object();
      for (const auto& k : Config::schema()) {
        nlohmann::json d = {{"default", k.default_value}, {"source", k.source}, {"doc", k.doc}};
        if (!k.unit.empty()) d["unit"] = k.unit;
        if (k.min) d["min"] = *k.min;
        if (k.max) d["max"] = *k.max;
        if (k.min_exclusive) d["min_exclusive"] = true;
        if (k.max_exclusive) d["max_exclusive"] = true;
        if (!k.choices.empty()) d["choices"] = k.choices;
        out[k.key] = d;
      }
      std::cout << out.dump(2) << "\n";
      return;
    }
    std::cout << resolve_config(*options).to_json().dump(2) << "\n";
  });
}

}  // namespace mslsim::tools
