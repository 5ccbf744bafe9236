# coupling/: one folder per coupling (moving_load, ...). Depends on core and subsystems.
file(GLOB_RECURSE HSTSIM_COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(hstsim_coupling STATIC ${HSTSIM_COUPLING_SOURCES})
target_include_directories(hstsim_coupling PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hstsim_coupling PUBLIC hstsim_subsystems hstsim_core PRIVATE hstsim_project_options)
