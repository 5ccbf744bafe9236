# subsystems/: one folder per physical subsystem (bridge, moving_loads, ...). Depends on core.
file(GLOB_RECURSE HSTSIM_SUBSYSTEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(hstsim_subsystems STATIC ${HSTSIM_SUBSYSTEM_SOURCES})
target_include_directories(hstsim_subsystems PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(hstsim_subsystems PUBLIC hstsim_core PRIVATE hstsim_project_options)
