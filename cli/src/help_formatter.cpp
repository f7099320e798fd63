#include "help_formatter.hpp"

#include <vector>

namespace cli {
namespace {

constexpr std::size_t kLineWidth = 80;

// How an option appears in the usage line: "--config FILE.yaml",
// "[--best-effort]", "[SCENARIO.yaml]".
std::string usage_item(const CLI::Option& option) {
  std::string item;
  if (option.nonpositional()) {
    item = option.get_lnames().empty() ? "-" + option.get_snames().front()
                                       : "--" + option.get_lnames().front();
    if (option.get_type_size() != 0 && !option.get_type_name().empty()) {
      item += " " + option.get_type_name();
    }
  } else {
    item = option.get_name(true, false);
    if (option.get_expected_max() > 1) {
      item += "...";
    }
  }
  return option.get_required() ? item : "[" + item + "]";
}

// "usage: NAME" and the items, each continuation line indented under the
// first item.
std::string wrap_usage(const std::string& name, const std::vector<std::string>& items) {
  const std::string head = "usage: " + name;
  const std::string indent(head.size() + 1, ' ');
  std::string text = head;
  std::size_t line_length = head.size();
  for (const std::string& item : items) {
    if (line_length + 1 + item.size() > kLineWidth && line_length > head.size()) {
      text += "\n" + indent + item;
      line_length = indent.size() + item.size();
    } else {
      text += " " + item;
      line_length += 1 + item.size();
    }
  }
  return text + "\n";
}

}  // namespace

HelpFormatter::HelpFormatter() {
  column_width(26);
  label("Positionals", "arguments");
}

std::string HelpFormatter::make_usage(const CLI::App* app, std::string name) const {
  std::vector<std::string> items;
  if (!app->get_subcommands({}).empty()) {
    items = {"<command>", "[options]"};
  } else {
    for (const CLI::Option* option : app->get_options()) {
      if (option != app->get_help_ptr() && !option->get_group().empty()) {
        items.push_back(usage_item(*option));
      }
    }
  }
  return wrap_usage(name, items);
}

std::string HelpFormatter::make_option_opts(const CLI::Option* option) const {
  std::string text;
  if (option->get_type_size() != 0 && !option->get_type_name().empty()) {
    text += " " + option->get_type_name();
  }
  if (option->get_required()) {
    text += " (required)";
  }
  return text;
}

std::string HelpFormatter::make_help(const CLI::App* app, std::string name,
                                     CLI::AppFormatMode mode) const {
  if (mode == CLI::AppFormatMode::Sub) {
    return make_expanded(app);
  }
  std::string text = make_usage(app, name);
  if (!app->get_description().empty()) {
    text += app->get_description() + "\n";
  }
  text += make_positionals(app);
  // A program's only option is --help; its commands have their own.
  if (app->get_subcommands({}).empty()) {
    text += make_groups(app, mode);
  }
  text += make_subcommands(app, mode);
  // A footer made by a function comes with a line break of its own.
  std::string footer = app->get_footer();
  while (!footer.empty() && footer.back() == '\n') {
    footer.pop_back();
  }
  if (!footer.empty()) {
    text += "\n" + footer + "\n";
  }
  return text;
}

}  // namespace cli
