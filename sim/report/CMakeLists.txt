# sim/report/: the HTML session report's page. The web code (web/, three.js
# and uPlot from npm, package-lock.json) is bundled by build.mjs (esbuild)
# into one page template, which is compiled into the sim_report_page library
# as bytes, so handsim writes a self-contained report from wherever it runs.
# The npm packages are installed by toolchain/install-deps.sh (npm ci).
# On by default in native builds; cross and fuzz builds write no report
# (their handsim says so for --html), so they need no Node.js.
set(hand_html_report_default ON)
if(CMAKE_CROSSCOMPILING OR HAND_BUILD_FUZZERS)
  set(hand_html_report_default OFF)
endif()
option(HAND_HTML_REPORT "Build the HTML session report's page (needs Node.js and npm ci in sim/report)"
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
      message(FATAL_ERROR "HAND_HTML_REPORT: sim/report/node_modules/${package} is missing; run "
                          "toolchain/install-deps.sh (npm ci in sim/report), or configure with "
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
  # No page: the library says so, and handsim refuses --html.
  file(WRITE ${page_cpp}.in
       "#include \"sim/report_page.hpp\"\nnamespace sim {\nstd::string_view report_page_template() "
       "noexcept { return {}; }\n}  // namespace sim\n")
  configure_file(${page_cpp}.in ${page_cpp} COPYONLY)
endif()

add_library(sim_report_page STATIC ${page_cpp})
target_include_directories(sim_report_page PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# What every report's data is made of (scene triangles, link poses,
# contacts) and the page writer: for handsim's session report and
# grasp-tool's plan report.
add_library(sim_report STATIC src/report_data.cpp src/scene_geometry.cpp)
target_include_directories(sim_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sim_report
  PUBLIC planner_models nlohmann_json::nlohmann_json
  PRIVATE sim_report_page hand_warnings)
