// `grasp-tool quality`: epsilon, volume and closure of a contact set read
// from JSON (format in planner/quality/contacts_json.hpp), printed as one
// JSON object. Exit 0 on success, 2 on bad usage or bad input, 1 when the
// hull code itself failed.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>
#include <string>
#include <string_view>

#include "planner/quality/contacts_json.hpp"
#include "planner/quality/grasp_quality.hpp"

namespace {

using namespace planner::quality;

constexpr const char* kUsage =
    "usage: grasp-tool quality --contacts FILE.json [--method fast|qhull] [--gws l1|linf]\n";

int usage_error(const std::string& message) {
  std::fprintf(stderr, "grasp-tool quality: %s\n%s", message.c_str(), kUsage);
  return 2;
}

}  // namespace

int run_quality_command(std::span<char*> arguments) {
  std::string contacts_path;
  QualityMethod method = QualityMethod::fast;
  GwsNorm norm = GwsNorm::l1;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string_view option = arguments[i];
    if (option == "--help" || option == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (i + 1 >= arguments.size()) {
      return usage_error("option '" + std::string(option) + "' needs a value or is unknown");
    }
    const std::string_view value = arguments[++i];
    if (option == "--contacts") {
      contacts_path = value;
    } else if (option == "--method") {
      if (value == "fast") {
        method = QualityMethod::fast;
      } else if (value == "qhull") {
        method = QualityMethod::qhull;
      } else {
        return usage_error("--method must be fast or qhull, not '" + std::string(value) + "'");
      }
    } else if (option == "--gws") {
      if (value == "l1") {
        norm = GwsNorm::l1;
      } else if (value == "linf") {
        norm = GwsNorm::linf;
      } else {
        return usage_error("--gws must be l1 or linf, not '" + std::string(value) + "'");
      }
    } else {
      return usage_error("unknown option '" + std::string(option) + "'");
    }
  }
  if (contacts_path.empty()) {
    return usage_error("--contacts FILE.json is required");
  }
  std::ifstream file(contacts_path);
  if (!file) {
    std::fprintf(stderr, "grasp-tool quality: %s: cannot open\n", contacts_path.c_str());
    return 2;
  }
  std::stringstream text;
  text << file.rdbuf();
  const ContactsParse parse = parse_contacts_json(text.str(), contacts_path);
  if (!parse.grasp) {
    std::fprintf(stderr, "grasp-tool quality: %s\n", parse.error.c_str());
    return 2;
  }
  const GraspQualityReport report = evaluate_grasp(*parse.grasp, method, norm);
  if (report.error) {
    std::fprintf(stderr, "grasp-tool quality: %s: %s\n", contacts_path.c_str(),
                 report.error->c_str());
    return 2;
  }
  if (report.gws.status == QualityStatus::numerical_failure ||
      report.gws.status == QualityStatus::capacity_exceeded) {
    std::fprintf(stderr, "grasp-tool quality: %s: hull computation failed (%s)\n",
                 contacts_path.c_str(), std::string(to_string(report.gws.status)).c_str());
    return 1;
  }
  const nlohmann::ordered_json out = {{"epsilon", report.gws.epsilon},
                                      {"volume", report.gws.volume},
                                      {"force_closure", report.force_closure},
                                      {"form_closure", report.form_closure}};
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
