// The HTML session report's page template (planner/report/template.html with
// its script and style inlined by build.mjs): one self-contained page with
// the single placeholder kSessionDataPlaceholder, where the session's JSON
// goes.
#pragma once

#include <string_view>

namespace planner::report {

inline constexpr std::string_view kSessionDataPlaceholder = "/*__SESSION_DATA__*/";

// Empty when the build has no page (HAND_HTML_REPORT=OFF).
std::string_view report_page_template() noexcept;

}  // namespace planner::report
