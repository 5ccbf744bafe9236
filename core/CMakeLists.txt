add_library(hstsim_core
  src/error.cpp
  src/schema.cpp
  src/state_archive.cpp
  src/frame_element.cpp
  src/structural_integrator.cpp
  src/ode_integrator.cpp
  src/modal.cpp
  src/serial_vector_ops.cpp
  src/sparse_factor.cpp
  src/complex_sparse_lu.cpp
  src/cosim.cpp
  src/signal.cpp
)
target_include_directories(hstsim_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_include_directories(hstsim_core SYSTEM PUBLIC ${SPECTRA_INCLUDE_DIR})
target_link_libraries(hstsim_core
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
         SUNDIALS::idas SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu KLU::KLU CHOLMOD::CHOLMOD
         SUNDIALS::cvode SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  PRIVATE hstsim_project_options)
