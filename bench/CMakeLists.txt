# Benchmarks (not tests): bench/quickstart.sh (the quickstart case) and this program.
add_executable(bench_wheel_rail_contact wheel_rail_contact.cpp)
target_link_libraries(bench_wheel_rail_contact PRIVATE hstsim_coupling hstsim_project_options)
target_compile_definitions(bench_wheel_rail_contact PRIVATE HSTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_wheel_rail_contact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
