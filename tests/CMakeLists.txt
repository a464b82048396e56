# One doctest executable per module (tests/test_<module>.cpp); every TEST_CASE becomes a CTest test.
find_package(doctest REQUIRED)
include(doctest)

add_library(tptdg_test_main STATIC test_main.cpp)
target_link_libraries(tptdg_test_main PUBLIC doctest::doctest)
target_compile_definitions(tptdg_test_main PUBLIC
  TPTDG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TPTDG_BINARY_DIR="${PROJECT_BINARY_DIR}")

function(tptdg_add_test name)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE tptdg_test_main ${ARGN} $<BUILD_INTERFACE:tptdg_warnings>)
  doctest_discover_tests(test_${name} TEST_PREFIX "${name}: " WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
add_executable(tptdg_animation_driver animation_driver.cpp)
target_link_libraries(tptdg_animation_driver PRIVATE tptdg::render $<BUILD_INTERFACE:tptdg_warnings>)
tptdg_add_test(frame_sink tptdg::render PkgConfig::TPTDG_LIBAV PkgConfig::TPTDG_GIF)
tptdg_add_test(animation tptdg::render)
target_compile_definitions(test_animation PRIVATE TPTDG_ANIMATION_DRIVER="$<TARGET_FILE:tptdg_animation_driver>")
add_dependencies(test_animation tptdg_animation_driver)
tptdg_add_test(palette tptdg::render)
tptdg_add_test(progress tptdg::render)
