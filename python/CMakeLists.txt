# The Python package tptdg: the extension tptdg._tptdg (pybind11) and the pure-Python front end,
# assembled in build/python/ (PYTHONPATH=build/python) and installed where the interpreter finds it.
#
# The interpreter must be the one Debian's pybind11 and NumPy belong to: /usr/bin/python3 when it
# exists, unless Python3_EXECUTABLE names another (a pyenv or conda python on PATH may lack NumPy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the package is built for and tested with")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.10 REQUIRED CONFIG)
# For the tests (tests/CMakeLists.txt): they run with this interpreter, never the one on PATH.
set(TPTDG_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter of the Python package")

# NO_EXTRAS: no link-time optimisation of the one binding file (slow links for nothing).
pybind11_add_module(tptdg_python MODULE NO_EXTRAS module.cpp)
set_target_properties(tptdg_python PROPERTIES OUTPUT_NAME _tptdg LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/tptdg)
target_link_libraries(tptdg_python PRIVATE tptdg_figures tptdg_grid tptdg_json_output Threads::Threads $<BUILD_INTERFACE:tptdg_warnings>)

# The pure-Python files are copied next to the extension, so build/python/tptdg is the package.
set(tptdg_python_files __init__.py __init__.pyi dask.py dask.pyi py.typed)
foreach(file IN LISTS tptdg_python_files)
  configure_file(tptdg/${file} ${PROJECT_BINARY_DIR}/python/tptdg/${file} COPYONLY)
endforeach()

# Installed under the prefix where the interpreter looks: its own platlib directory when that
# lies under the prefix (Debian, prefix /usr/local: lib/python3.11/dist-packages), else the
# standard lib/pythonX.Y/site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE tptdg_platlib OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${tptdg_platlib}" NORMALIZE tptdg_platlib_under_prefix)
if(tptdg_platlib_under_prefix)
  file(RELATIVE_PATH tptdg_python_default_dir ${CMAKE_INSTALL_PREFIX} ${tptdg_platlib})
else()
  set(tptdg_python_default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(TPTDG_PYTHON_INSTALL_DIR ${tptdg_python_default_dir} CACHE STRING
    "Where the Python package tptdg is installed, relative to CMAKE_INSTALL_PREFIX")
# The extension finds the installed libraries from its own place.
file(RELATIVE_PATH tptdg_python_to_libdir ${CMAKE_INSTALL_PREFIX}/${TPTDG_PYTHON_INSTALL_DIR}/tptdg
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(tptdg_python PROPERTIES INSTALL_RPATH "$ORIGIN/${tptdg_python_to_libdir}")
install(TARGETS tptdg_python LIBRARY DESTINATION ${TPTDG_PYTHON_INSTALL_DIR}/tptdg)
list(TRANSFORM tptdg_python_files PREPEND tptdg/)
install(FILES ${tptdg_python_files} DESTINATION ${TPTDG_PYTHON_INSTALL_DIR}/tptdg)
