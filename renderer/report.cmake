# The report generator (report*.cpp): mustache templates -> self-contained HTML, printed to PDF by
# headless Chromium at run time. Included from renderer/CMakeLists.txt.
#
# A static library of its own, tptdg::report, on top of tptdg::render: Debian's libmstch.a is
# built without -fPIC, so it cannot be linked into the shared libtptdg_render.so ("relocation
# R_X86_64_PC32 ... recompile with -fPIC"), but it links into (PIE) executables.
find_package(mstch REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

# The default templates are compiled in, so an installed tool needs no data directory; a user's
# template directory replaces them at run time. Regenerated whenever a template file changes.
set(tptdg_report_template_files report.html.mustache section.mustache table.mustache
    figure.mustache report.css)
set(tptdg_report_template_paths "")
foreach(file IN LISTS tptdg_report_template_files)
  list(APPEND tptdg_report_template_paths ${PROJECT_SOURCE_DIR}/templates/report/${file})
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_builtin_templates.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/report_builtin_templates.cpp
          -DDIR=${PROJECT_SOURCE_DIR}/templates/report "-DFILES=${tptdg_report_template_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/report_embed.cmake
  DEPENDS ${tptdg_report_template_paths} ${CMAKE_CURRENT_SOURCE_DIR}/report_embed.cmake
  COMMENT "Embedding the report templates"
  VERBATIM)

add_library(tptdg_report STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/report.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_check.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_chromium.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_devtools.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_html.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_template.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_util.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_builtin_templates.cpp)
add_library(tptdg::report ALIAS tptdg_report)
# Position-independent: the Python extension (python/) links it through tptdg::figures.
set_target_properties(tptdg_report PROPERTIES EXPORT_NAME report POSITION_INDEPENDENT_CODE ON)
target_include_directories(tptdg_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(tptdg_report PUBLIC cxx_std_20)
target_link_libraries(tptdg_report
  PUBLIC tptdg::render
  PRIVATE mstch::mstch nlohmann_json::nlohmann_json $<BUILD_INTERFACE:tptdg_warnings>)
