# The drawing library tptdg::render: scenes, Cairo and OSMesa canvases, figures, animation, reports.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(tptdg_render SHARED
  atomic_output.cpp
  image.cpp
)
add_library(tptdg::render ALIAS tptdg_render)
set_target_properties(tptdg_render PROPERTIES EXPORT_NAME render OUTPUT_NAME tptdg_render
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tptdg_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tptdg_render
  PUBLIC tptdg::solver
  PRIVATE PkgConfig::CAIRO Threads::Threads $<BUILD_INTERFACE:tptdg_warnings>)
pkg_check_modules(TPTDG_LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil libswscale)
pkg_check_modules(TPTDG_GIF REQUIRED IMPORTED_TARGET GLOBAL libgif)
target_sources(tptdg_render PRIVATE animation.cpp animation_spec.cpp frame_sink.cpp gif_sink.cpp mp4_sink.cpp palette.cpp png_frames_sink.cpp progress.cpp test_pattern.cpp)
target_link_libraries(tptdg_render PRIVATE PkgConfig::TPTDG_LIBAV PkgConfig::TPTDG_GIF)
