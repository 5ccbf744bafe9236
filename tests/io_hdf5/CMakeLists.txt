hstsim_add_gtest(test_io_hdf5
  SOURCES test_results_file.cpp test_checkpoint_store.cpp
  LIBS hstsim_io
  LABELS unit)
