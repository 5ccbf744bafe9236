# io/: case files (YAML, strict schema visitor), results and checkpoints (HDF5).
# Depends on core only. All HDF5 calls happen on the scheduler's thread.
file(GLOB HSTSIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hstsim_io ${HSTSIM_IO_SOURCES})
target_include_directories(hstsim_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hstsim_io
  PUBLIC hstsim_core ${HSTSIM_YAML_TARGET} hdf5::hdf5 hdf5::hdf5_hl
  PRIVATE hstsim_project_options)
