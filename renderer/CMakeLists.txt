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
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # headless OpenGL for the 3-D canvas
target_sources(tptdg_render PRIVATE gl_axes.cpp gl_camera.cpp gl_canvas.cpp gl_context.cpp gl_functions.cpp gl_mesh.cpp gl_scene.cpp gl_shaders.cpp)
target_link_libraries(tptdg_render PRIVATE PkgConfig::OSMESA)

# 2-D drawing core: scene, styles, figure layout, Cairo canvas (all text through Pango).
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
target_sources(tptdg_render PRIVATE
  scene.cpp style.cpp figure.cpp cairo_canvas.cpp detail/text_engine.cpp)
target_include_directories(tptdg_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tptdg_render PRIVATE PkgConfig::PANGOCAIRO PkgConfig::FONTCONFIG)
target_compile_definitions(tptdg_render PRIVATE
  TPTDG_TEMPLATES_DIR="${PROJECT_SOURCE_DIR}/templates")
pkg_check_modules(TPTDG_LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil libswscale)
pkg_check_modules(TPTDG_GIF REQUIRED IMPORTED_TARGET GLOBAL libgif)
target_sources(tptdg_render PRIVATE animation.cpp animation_spec.cpp frame_sink.cpp gif_sink.cpp mp4_sink.cpp palette.cpp png_frames_sink.cpp progress.cpp test_pattern.cpp)
target_link_libraries(tptdg_render PRIVATE PkgConfig::TPTDG_LIBAV PkgConfig::TPTDG_GIF)
include(${CMAKE_CURRENT_SOURCE_DIR}/report.cmake)  # the report generator: templates -> HTML and PDF
