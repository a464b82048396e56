# Figure builders: the one place where games meet drawing. Turns played scenarios into figures,
# and runs figure manifests. Static (it links the static tptdg::report); installed as
# tptdg::figures with its headers under include/tptdg/figures/.
add_library(tptdg_figures STATIC
  game_play.cpp
  layers.cpp
  game_panel.cpp
  figure_settings.cpp
  figure_job.cpp
  paper_figures.cpp
  latex_figures.cpp
  figure_build.cpp
  manifest.cpp
  game_animation.cpp
  orbit_animation.cpp
  game_report.cpp
  view3d.cpp
  target3d.cpp
  landscape.cpp
  tube.cpp
  game3d.cpp
  game3d_animation.cpp
  space_figure.cpp
  compare_figure.cpp
  team_play.cpp
  team_panel.cpp
  team_animation.cpp
)
add_library(tptdg::figures ALIAS tptdg_figures)
# Position-independent: the Python extension (python/) links it.
set_target_properties(tptdg_figures PROPERTIES EXPORT_NAME figures POSITION_INDEPENDENT_CODE ON)
target_include_directories(tptdg_figures PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_compile_features(tptdg_figures PUBLIC cxx_std_20)
target_link_libraries(tptdg_figures PUBLIC tptdg::solver tptdg::team tptdg::render tptdg::report
                      PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads $<BUILD_INTERFACE:tptdg_warnings>)
