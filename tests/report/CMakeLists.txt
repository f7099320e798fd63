# The HTML report's recording (unit), and the browser tests of the HTML
# reports (issue 17; label browser): the
# default session's report, written by handsim, a plan's and a handctl
# run's (from the threads test of handctl's report), opened in Debian's headless
# Chromium by planner/report/test/ (node's test runner, puppeteer-core). Host
# builds with the report page only: the browser and Node.js are host tools.
hand_add_gtest(report_tests
  SOURCES session_recording_test.cpp recording_report_test.cpp
  LIBRARIES sim_session)

if(NOT HAND_HTML_REPORT OR CMAKE_CROSSCOMPILING)
  return()
endif()

set(out ${CMAKE_CURRENT_BINARY_DIR}/browser)
file(MAKE_DIRECTORY ${out})
add_test(NAME report.default_session
         COMMAND handsim run --quiet --html ${out}/default.html --report ${out}/default.json)
set_tests_properties(report.default_session PROPERTIES
  FIXTURES_SETUP report_default LABELS browser TIMEOUT 180)

# A deterministic plan (the same bytes every run) with its lift tests.
add_test(NAME report.plan
         COMMAND sh -c "\"$1\" plan --hand barrett --object cylinder --approach-from 0,0,1 \
                 --seed 1 --deterministic --lift-test --json --html \"$2/plan.html\" > \"$2/plan.json\""
                 report_plan $<TARGET_FILE:grasp-tool> ${out})
set_tests_properties(report.plan PROPERTIES FIXTURES_SETUP report_plan LABELS browser TIMEOUT 180)

# A handctl run's page: the threads test of handctl's report keeps it.
add_test(NAME report.handctl_page COMMAND handctl_report_threads_tests)
set_tests_properties(report.handctl_page PROPERTIES
  FIXTURES_SETUP report_handctl LABELS browser TIMEOUT 120
  ENVIRONMENT "HAND_HANDCTL_HTML=${out}/handctl.html")

# Alone on the machine (RUN_SERIAL): the test asserts a load time.
add_test(NAME report.browser
         COMMAND ${HAND_NODE_EXECUTABLE} --test ${PROJECT_SOURCE_DIR}/planner/report/test/report_browser.test.mjs)
set_tests_properties(report.browser PROPERTIES
  FIXTURES_REQUIRED "report_default;report_plan;report_handctl" LABELS browser TIMEOUT 300 RUN_SERIAL TRUE
  ENVIRONMENT "HAND_REPORT_HTML=${out}/default.html;HAND_REPORT_JSON=${out}/default.json;HAND_REPORT_OUT=${out};HAND_PLAN_HTML=${out}/plan.html;HAND_PLAN_JSON=${out}/plan.json;HAND_HANDCTL_HTML=${out}/handctl.html")
