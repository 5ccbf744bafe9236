# app/: the composition root (case assembly, run loop, report) and the hstsim executable.
add_library(hstsim_app case_config_io.cpp simulation.cpp runner.cpp progress.cpp report.cpp sweep.cpp line_table.cpp wheelrail_command.cpp stability_command.cpp cwc_command.cpp)
target_include_directories(hstsim_app PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hstsim_app
  PUBLIC hstsim_coupling hstsim_subsystems hstsim_io hstsim_core nlohmann_json::nlohmann_json
  PRIVATE hstsim_project_options)

add_executable(hstsim main.cpp)
target_link_libraries(hstsim PRIVATE hstsim_app CLI11::CLI11 hstsim_project_options)
# `hstsim plot` runs the Python package of this source tree (HSTSIM_PYTHON_DIR overrides it).
target_compile_definitions(hstsim PRIVATE HSTSIM_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
set_target_properties(hstsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
