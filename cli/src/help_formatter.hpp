// The help layout of every command: "usage: NAME OPTIONS..." made from the
// options (required ones bare, the others in brackets, wrapped at 80
// columns), the description, then the arguments, options and commands.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace cli {

class HelpFormatter final : public CLI::Formatter {
 public:
  HelpFormatter();

  std::string make_usage(const CLI::App* app, std::string name) const override;
  // "--config FILE.yaml (required)": the rules between options (needs,
  // excludes) are for the description to say in words.
  std::string make_option_opts(const CLI::Option* option) const override;
  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override;
};

}  // namespace cli
