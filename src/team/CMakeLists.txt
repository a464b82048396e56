# The team layer tptdg::team (issue 8): many pursuers against many evaders, on top of the
# two-player solver: lenses, team barriers, the assignment (Boost.Graph matching, CBC set packing).
find_package(Boost 1.74 REQUIRED)
# CBC is opened on first use (tptdg/shared_library.hpp), not linked: its dozen libraries would
# otherwise load with every command. Its header is compiled against; dlopen asks for the soname of
# the libCbcSolver that pkg-config found.
pkg_check_modules(CBC REQUIRED cbc)
set(tptdg_cbc_soname "")
foreach(library IN LISTS CBC_LINK_LIBRARIES)
  if(library MATCHES "libCbcSolver")
    file(REAL_PATH "${library}" file)
    execute_process(COMMAND ${CMAKE_READELF} -d "${file}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE failed)
    if(failed OR NOT dynamic MATCHES "Library soname: \\[([^]]+)\\]")
      message(FATAL_ERROR "cannot read the soname of ${file} with '${CMAKE_READELF} -d'")
    endif()
    set(tptdg_cbc_soname "${CMAKE_MATCH_1}")
  endif()
endforeach()
if(NOT tptdg_cbc_soname)
  message(FATAL_ERROR "pkg-config cbc names no libCbcSolver (install coinor-libcbc-dev)")
endif()
add_library(tptdg_team SHARED
  lens.cpp
  team_barrier.cpp
  assignment.cpp
  team_game.cpp
  team_simulate.cpp
  winning_region.cpp
)
add_library(tptdg::team ALIAS tptdg_team)
set_target_properties(tptdg_team PROPERTIES EXPORT_NAME team OUTPUT_NAME tptdg_team
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tptdg_team PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(tptdg_team PRIVATE ${CBC_INCLUDE_DIRS})
target_compile_definitions(tptdg_team PRIVATE TPTDG_SONAME_CBC="${tptdg_cbc_soname}")
target_link_libraries(tptdg_team PUBLIC tptdg::solver PRIVATE Boost::headers $<BUILD_INTERFACE:tptdg_warnings>)
