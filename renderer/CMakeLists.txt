# The drawing library tptdg::render: scenes, styles, figure layout, the Cairo canvas (PNG, SVG,
# PDF), the OSMesa canvas (headless 3-D), animation encoders (MP4, GIF, PNG frames); and, as a
# static library of its own, the report generator tptdg::report (report.cmake). Both stand on
# tptdg::base alone: nothing here links or includes the solver (tests/layering_test.cmake).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo pangoft2)  # pangoft2: the fontconfig font map
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng zlib)  # PNG files (png_encoder.cpp)
# Loaded at run time (tptdg/shared_library.hpp), not linked: OSMesa for the 3-D views, FFmpeg for MP4,
# giflib for GIF. Their headers are compiled against; dlopen asks for the soname of the library
# pkg-config found, read from the library itself so that it follows the installed version.
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(TPTDG_LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil)
pkg_check_modules(TPTDG_GIF REQUIRED IMPORTED_TARGET GLOBAL libgif)
set(tptdg_sonames)
foreach(library IN LISTS OSMESA_LINK_LIBRARIES TPTDG_LIBAV_LINK_LIBRARIES TPTDG_GIF_LINK_LIBRARIES)
  get_filename_component(name "${library}" NAME_WE)  # libavformat
  string(TOUPPER "${name}" name)
  file(REAL_PATH "${library}" file)
  execute_process(COMMAND ${CMAKE_READELF} -d "${file}" OUTPUT_VARIABLE dynamic RESULT_VARIABLE failed)
  if(failed OR NOT dynamic MATCHES "Library soname: \\[([^]]+)\\]")
    message(FATAL_ERROR "cannot read the soname of ${file} with '${CMAKE_READELF} -d'")
  endif()
  list(APPEND tptdg_sonames "TPTDG_SONAME_${name}=\"${CMAKE_MATCH_1}\"")
endforeach()

# The MP4 colour conversion runs over every pixel of every frame: -O3 vectorises its chroma loop too.
set_source_files_properties(yuv420.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")
add_library(tptdg_render SHARED
  # files that appear complete or not at all; raster images
  atomic_output.cpp image.cpp png_encoder.cpp image_compare.cpp
  # 2-D: scene, styles, layout, the walk both 2-D canvases share, the Cairo canvas (all text
  # through Pango), the PGF/TikZ canvas (texts as LaTeX)
  scene.cpp style.cpp figure.cpp detail/figure_walk.cpp cairo_canvas.cpp frame_renderer.cpp detail/text_engine.cpp
  pgf_canvas.cpp polyline.cpp latex_text.cpp svg_text_canvas.cpp preset.cpp
  # 3-D: OSMesa canvas
  gl_axes.cpp gl_camera.cpp gl_canvas.cpp gl_context.cpp gl_functions.cpp gl_mesh.cpp gl_scene.cpp gl_shaders.cpp
  # libraries loaded on first use
  osmesa_library.cpp ffmpeg_library.cpp giflib_library.cpp
  # animation: frame pipeline and sinks
  animation.cpp animation_spec.cpp frame_sink.cpp gif_sink.cpp mp4_sink.cpp yuv420.cpp palette.cpp png_frames_sink.cpp
  progress.cpp
)
add_library(tptdg::render ALIAS tptdg_render)
set_target_properties(tptdg_render PROPERTIES EXPORT_NAME render OUTPUT_NAME tptdg_render
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(tptdg_render
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${OSMESA_INCLUDE_DIRS} ${TPTDG_LIBAV_INCLUDE_DIRS} ${TPTDG_GIF_INCLUDE_DIRS})
# Where an installed library finds its data, relative to itself: lib/ -> ../share/tptdg/templates.
file(RELATIVE_PATH tptdg_templates_from_libdir ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/tptdg/templates)
target_compile_definitions(tptdg_render PRIVATE TPTDG_TEMPLATES_DIR="${PROJECT_SOURCE_DIR}/templates"
                           TPTDG_INSTALLED_TEMPLATES_FROM_LIBDIR="${tptdg_templates_from_libdir}"
                           ${tptdg_sonames})
target_compile_features(tptdg_render PUBLIC cxx_std_20)
target_link_libraries(tptdg_render
  PUBLIC tptdg::base
  PRIVATE PkgConfig::CAIRO PkgConfig::PANGOCAIRO PkgConfig::FONTCONFIG PkgConfig::LIBPNG Threads::Threads ${CMAKE_DL_LIBS}
          $<BUILD_INTERFACE:tptdg_warnings>)

include(${CMAKE_CURRENT_SOURCE_DIR}/report.cmake)

# A test helper, not installed: a synthetic animation for the encoder tests and benchmarks.
add_library(tptdg_test_pattern STATIC test_pattern.cpp)
target_include_directories(tptdg_test_pattern PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testing)
target_link_libraries(tptdg_test_pattern PUBLIC tptdg::render PRIVATE PkgConfig::CAIRO $<BUILD_INTERFACE:tptdg_warnings>)
