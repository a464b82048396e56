# The base library tptdg::base, below both the solver (tptdg::solver) and the renderer
# (tptdg::render), which share it and nothing else: the error type, number formatting, the input
# limits, reading input files, strict YAML, planar vectors, the version and libraries opened on
# first use (dlopen).
add_library(tptdg_base SHARED
  version.cpp
  format.cpp
  limits.cpp
  input_file.cpp
  yaml_reader.cpp
  shared_library.cpp
)
add_library(tptdg::base ALIAS tptdg_base)
# In the lowest library, so every process of ours has LeakSanitizer's suppressions.
if(TPTDG_SANITIZE)  # TPTDG_FUZZ sets it too
  target_sources(tptdg_base PRIVATE sanitizer_suppressions.cpp)
endif()
set_target_properties(tptdg_base PROPERTIES EXPORT_NAME base OUTPUT_NAME tptdg_base
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tptdg_base PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(tptdg_base PRIVATE TPTDG_VERSION="${PROJECT_VERSION}")
target_compile_features(tptdg_base PUBLIC cxx_std_20)  # the headers need C++20: so do their users
target_link_libraries(tptdg_base
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:tptdg_warnings>)
