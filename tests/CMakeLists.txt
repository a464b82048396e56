# One doctest executable per module (tests/test_<module>.cpp); every TEST_CASE becomes a CTest test.
find_package(doctest REQUIRED)
include(doctest)

add_library(tptdg_test_main STATIC test_main.cpp)
target_link_libraries(tptdg_test_main PUBLIC doctest::doctest tptdg::base)  # test_support.hpp: tptdg::Error
target_compile_definitions(tptdg_test_main PUBLIC
  TPTDG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TPTDG_BINARY_DIR="${PROJECT_BINARY_DIR}"
  $<$<BOOL:${TPTDG_SANITIZE}>:TPTDG_SANITIZED_BUILD>)

function(tptdg_add_test name)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE tptdg_test_main ${ARGN} $<BUILD_INTERFACE:tptdg_warnings>)
  doctest_discover_tests(test_${name} TEST_PREFIX "${name}: " WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# Tests that run the tptdg-figure binary get its path as TPTDG_CLI.
function(tptdg_add_cli_test name)
  tptdg_add_test(${name} ${ARGN})
  target_compile_definitions(test_${name} PRIVATE TPTDG_CLI="$<TARGET_FILE:tptdg_figure>")
  add_dependencies(test_${name} tptdg_figure)
endfunction()

# The base library and the solver.
tptdg_add_test(format tptdg::base)
tptdg_add_test(expression tptdg::solver)
tptdg_add_test(target tptdg::solver)
target_include_directories(test_target PRIVATE ${PROJECT_SOURCE_DIR}/src)  # curve_projection.hpp
tptdg_add_test(game tptdg::solver)
tptdg_add_test(capture_radius tptdg::solver)
tptdg_add_test(attack_point tptdg::solver)
tptdg_add_test(barrier_curve tptdg::solver)
tptdg_add_test(dispersal_curve tptdg::solver)
tptdg_add_test(simulate tptdg::solver)
tptdg_add_test(thinned_trajectory tptdg::solver)
tptdg_add_test(scenario tptdg::solver)
tptdg_add_test(target3 tptdg::solver)
tptdg_add_test(surface_mesh tptdg::solver)
tptdg_add_test(game3 tptdg::solver)
# Value grids: the library, and the grid command (TPTDG_CLI).
tptdg_add_cli_test(grid tptdg::grid)
tptdg_add_test(team tptdg::team)
tptdg_add_cli_test(compare tptdg::grid)

# The renderer. test_report draws its SVG/PNG fixtures with Cairo; test_image compares with its PNG writer.
pkg_check_modules(TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)
tptdg_add_test(atomic_output tptdg::render)
tptdg_add_test(scene tptdg::render)
tptdg_add_test(style tptdg::render)
tptdg_add_test(figure tptdg::render)
tptdg_add_test(cairo_canvas tptdg::render)
tptdg_add_test(frame_renderer tptdg::render)
tptdg_add_test(svg_text_canvas tptdg::render)
tptdg_add_test(preset tptdg::render)
tptdg_add_test(image tptdg::render PkgConfig::TEST_CAIRO)  # compared with Cairo's own PNG writer
tptdg_add_test(gl_canvas tptdg::render)
# test_frame_sink decodes the videos back to RGB with libswscale (the sink itself does not use it).
pkg_check_modules(TEST_SWSCALE REQUIRED IMPORTED_TARGET libswscale)
tptdg_add_test(frame_sink tptdg_test_pattern PkgConfig::TPTDG_LIBAV PkgConfig::TEST_SWSCALE PkgConfig::TPTDG_GIF)
target_include_directories(test_frame_sink PRIVATE ${PROJECT_SOURCE_DIR}/renderer)  # yuv420.hpp
add_executable(tptdg_animation_driver animation_driver.cpp)
target_link_libraries(tptdg_animation_driver PRIVATE tptdg_test_pattern $<BUILD_INTERFACE:tptdg_warnings>)
tptdg_add_test(animation tptdg_test_pattern)
target_compile_definitions(test_animation PRIVATE TPTDG_ANIMATION_DRIVER="$<TARGET_FILE:tptdg_animation_driver>")
add_dependencies(test_animation tptdg_animation_driver)
tptdg_add_test(palette tptdg::render)
tptdg_add_test(progress tptdg::render)
tptdg_add_test(report tptdg::report PkgConfig::TEST_CAIRO)
# The renderer's libraries, as built, need and use nothing of the solver: only tptdg::base.
add_test(NAME "layering: the renderer's libraries need no symbol of the solver"
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DREADELF=${CMAKE_READELF} -DSOLVER=$<TARGET_FILE:tptdg_solver>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.cmake
                 $<TARGET_FILE:tptdg_render> $<TARGET_FILE:tptdg_report> $<TARGET_FILE:tptdg_test_pattern>)

# Figures, animations, 3-D views and reports of games; the command line.
tptdg_add_test(figures tptdg_figures)
tptdg_add_test(team_figures tptdg_figures)
pkg_check_modules(CLI_TEST_FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)  # test_cli checks its font fixture
tptdg_add_cli_test(cli nlohmann_json::nlohmann_json PkgConfig::CLI_TEST_FONTCONFIG)
tptdg_add_cli_test(determinism)
tptdg_add_cli_test(team_cli nlohmann_json::nlohmann_json)
tptdg_add_cli_test(limits tptdg::base)
tptdg_add_cli_test(animate tptdg_figures)
tptdg_add_cli_test(views3d tptdg_figures)
tptdg_add_cli_test(game3d tptdg_figures)
tptdg_add_cli_test(report_command tptdg_figures nlohmann_json::nlohmann_json)
# The PGF/TikZ canvas; it compiles the paper's figures with pdflatex (TeX Live from install-deps.sh).
tptdg_add_cli_test(pgf_canvas tptdg_figures)
# What each command loads; a preloaded dlopen hides chosen libraries, as if not installed.
add_library(tptdg_hide_libraries MODULE hide_libraries.cpp)
target_link_libraries(tptdg_hide_libraries PRIVATE ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:tptdg_warnings>)
# Never instrumented: the preload reaches every child process, the sanitizers' symbolizer included,
# which has no sanitizer runtime to resolve an instrumented library's symbols.
set_target_properties(tptdg_hide_libraries PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "")
tptdg_add_cli_test(startup)
target_compile_definitions(test_startup PRIVATE TPTDG_HIDE_LIBRARIES="$<TARGET_FILE:tptdg_hide_libraries>")
add_dependencies(test_startup tptdg_hide_libraries)

# The installed package: a downstream CMake project (find_package) and a pkg-config build use the
# solver, a figure and a report; the installed tool reads its installed data. Not under the
# sanitizers: the downstream program is built without them and cannot load instrumented libraries.
if(NOT TPTDG_SANITIZE)
  add_test(NAME "install: downstream CMake and pkg-config consumers, the installed tool's data"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/downstream_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/downstream
                   $<$<TARGET_EXISTS:tptdg_python>:${TPTDG_PYTHON_EXECUTABLE}> $<$<TARGET_EXISTS:tptdg_python>:${TPTDG_PYTHON_INSTALL_DIR}>)
endif()

# The Python package's pytest suites (tests/python/test_*.py), one CTest test each, run by the
# interpreter the package was built for (never the python3 on PATH) on build/python. Not under the
# sanitizers, where the package is not built (an instrumented extension needs an instrumented python).
if(TARGET tptdg_python)
  file(GLOB tptdg_pytest_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS tptdg_pytest_files)
    get_filename_component(suite ${file} NAME_WE)
    add_test(NAME "python: ${suite}"
             COMMAND ${TPTDG_PYTHON_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties("python: ${suite}" PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;TPTDG_SOURCE_DIR=${PROJECT_SOURCE_DIR};TPTDG_CLI=$<TARGET_FILE:tptdg_figure>")
  endforeach()
endif()
