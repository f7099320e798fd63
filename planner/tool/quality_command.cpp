// `grasp-tool quality`: epsilon, volume and closure of a contact set read
// from JSON (format in planner/quality/contacts_json.hpp), printed as one
// JSON object. Exit 0 on success, 2 on bad usage or bad input, 1 when the
// hull code itself failed.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>

#include "cli/command_line.hpp"
#include "cli/validators.hpp"
#include "planner/quality/contacts_json.hpp"
#include "planner/quality/grasp_quality.hpp"

namespace {

using namespace planner::quality;

struct QualityOptions {
  std::string contacts_path;
  QualityMethod method = QualityMethod::fast;
  GwsNorm norm = GwsNorm::l1;
};

// nullopt: parsed; else the exit code.
std::optional<int> parse_options(std::span<const std::string_view> arguments,
                                 QualityOptions& options) {
  cli::CommandLine command_line(
      "grasp-tool quality",
      "Prints {\"epsilon\", \"volume\", \"force_closure\", \"form_closure\"} of the\n"
      "contacts (format in planner/quality/contacts_json.hpp).");
  CLI::App& app = command_line.app();
  app.add_option("--contacts", options.contacts_path, "the contact set")
      ->required()
      ->type_name("FILE.json");
  cli::add_choice(app, "--method", options.method,
                  {{"fast", QualityMethod::fast}, {"qhull", QualityMethod::qhull}},
                  "exact epsilon on fixed memory, or Qhull\n(default fast)");
  cli::add_choice(app, "--gws", options.norm, {{"l1", GwsNorm::l1}, {"linf", GwsNorm::linf}},
                  "the grasp wrench space (default l1)");
  return command_line.parse(arguments);
}

}  // namespace

int run_quality_command(std::span<const std::string_view> arguments) {
  QualityOptions options;
  if (const std::optional<int> exit_code = parse_options(arguments, options)) {
    return *exit_code;
  }
  const std::string& contacts_path = options.contacts_path;
  const QualityMethod method = options.method;
  const GwsNorm norm = options.norm;
  std::ifstream file(contacts_path);
  if (!file) {
    std::fprintf(stderr, "grasp-tool quality: %s: cannot open\n", contacts_path.c_str());
    return cli::kExitUsage;
  }
  std::stringstream text;
  text << file.rdbuf();
  const ContactsParse parse = parse_contacts_json(text.str(), contacts_path);
  if (!parse.grasp) {
    std::fprintf(stderr, "grasp-tool quality: %s\n", parse.error.c_str());
    return cli::kExitUsage;
  }
  const GraspQualityReport report = evaluate_grasp(*parse.grasp, method, norm);
  if (report.error) {
    std::fprintf(stderr, "grasp-tool quality: %s: %s\n", contacts_path.c_str(),
                 report.error->c_str());
    return cli::kExitUsage;
  }
  if (report.gws.status == QualityStatus::numerical_failure ||
      report.gws.status == QualityStatus::capacity_exceeded) {
    std::fprintf(stderr, "grasp-tool quality: %s: hull computation failed (%s)\n",
                 contacts_path.c_str(), std::string(to_string(report.gws.status)).c_str());
    return cli::kExitFailure;
  }
  const nlohmann::ordered_json out = {{"epsilon", report.gws.epsilon},
                                      {"volume", report.gws.volume},
                                      {"force_closure", report.force_closure},
                                      {"form_closure", report.form_closure}};
  std::printf("%s\n", out.dump().c_str());
  return cli::kExitOk;
}
