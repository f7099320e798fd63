# planner/report/: the HTML reports' page. The web code (web/, three.js and
# uPlot from npm, package-lock.json) is bundled by build.mjs (esbuild, run by
# the build machine's Node.js) into one page template, which is compiled into
# the planner_report_page library as bytes, so handctl, handsim and
# grasp-tool write a self-contained report from wherever they run (the
# prosthesis computer included: the page is data, the same for every target).
# The npm packages are installed by toolchain/install-deps.sh (npm ci).
# On by default; fuzz builds write no report (they need no Node.js), and
# HAND_HTML_REPORT=OFF builds binaries that refuse --html.
set(hand_html_report_default ON)
if(HAND_BUILD_FUZZERS)
  set(hand_html_report_default OFF)
endif()
option(HAND_HTML_REPORT "Build the HTML session report's page (needs Node.js and npm ci in planner/report)"
       ${hand_html_report_default})

set(page_cpp ${CMAKE_CURRENT_BINARY_DIR}/report_page_bytes.cpp)
if(HAND_HTML_REPORT)
  find_program(HAND_NODE_EXECUTABLE node)
  if(NOT HAND_NODE_EXECUTABLE)
    message(FATAL_ERROR "HAND_HTML_REPORT: node (Node.js) not found; run toolchain/install-deps.sh, "
                        "or configure with -DHAND_HTML_REPORT=OFF")
  endif()
  foreach(package three uplot esbuild)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/${package}/package.json)
      message(FATAL_ERROR "HAND_HTML_REPORT: planner/report/node_modules/${package} is missing; run "
                          "toolchain/install-deps.sh (npm ci in planner/report), or configure with "
                          "-DHAND_HTML_REPORT=OFF")
    endif()
  endforeach()
  set(page ${CMAKE_CURRENT_BINARY_DIR}/report_page.html)
  file(GLOB web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
  add_custom_command(
    OUTPUT ${page}
    COMMAND ${HAND_NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${page}
    DEPENDS build.mjs template.html package-lock.json ${web_sources}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Bundling the HTML report page")
  add_custom_command(
    OUTPUT ${page_cpp}
    COMMAND ${CMAKE_COMMAND} -DPAGE=${page} -DOUT=${page_cpp} -P
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
    DEPENDS ${page} embed_page.cmake
    COMMENT "Embedding the HTML report page")
else()
  # No page: the library says so, and --html is refused.
  file(WRITE ${page_cpp}.in
       "#include \"planner/report/report_page.hpp\"\nnamespace planner::report {\nstd::string_view report_page_template() "
       "noexcept { return {}; }\n}  // namespace planner::report\n")
  configure_file(${page_cpp}.in ${page_cpp} COPYONLY)
endif()

add_library(planner_report_page STATIC ${page_cpp})
target_include_directories(planner_report_page PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# What every report's data is made of (scene triangles, link poses,
# contacts) and the page writer: for the session reports (firmware's
# recording) and grasp-tool's plan report.
add_library(planner_report STATIC src/report_data.cpp src/scene_geometry.cpp)
target_include_directories(planner_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_report
  PUBLIC planner_models nlohmann_json::nlohmann_json
  PRIVATE planner_report_page hand_warnings)
