# The value grids tptdg::grid (static, position-independent: linked by the CLI and the Python
# package): lattices, the quantities, computing them on all cores, and reading and writing grid
# files (.npy ourselves, .h5 with libhdf5, .mat with matio, .csv).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # FindHDF5 needs the C language enabled
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
add_library(tptdg_grid STATIC
  lattice.cpp
  quantity.cpp
  grid_metadata.cpp
  compute_grid.cpp
  grid_format.cpp
  grid_reader.cpp
  compare.cpp
  grid_writer.cpp
  npy_file.cpp
  hdf5_file.cpp
  mat_file.cpp
  csv_file.cpp
  shard_merge.cpp
)
add_library(tptdg::grid ALIAS tptdg_grid)
set_target_properties(tptdg_grid PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(tptdg_grid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tptdg_grid
  PUBLIC tptdg::solver Threads::Threads
  PRIVATE PkgConfig::HDF5 PkgConfig::MATIO nlohmann_json::nlohmann_json $<BUILD_INTERFACE:tptdg_warnings>)
