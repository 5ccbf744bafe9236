# Finds SuiteSparse KLU (Debian's libsuitesparse-dev ships neither a CMake config nor a .pc).
# Defines the INTERFACE IMPORTED target KLU::KLU and KLU_FOUND.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
foreach(lib klu btf amd colamd suitesparseconfig)
  find_library(KLU_${lib}_LIBRARY NAMES ${lib})
  list(APPEND KLU_LIBRARIES ${KLU_${lib}_LIBRARY})
  list(APPEND KLU_REQUIRED_VARS KLU_${lib}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(KLU REQUIRED_VARS KLU_INCLUDE_DIR ${KLU_REQUIRED_VARS})
if(KLU_FOUND AND NOT TARGET KLU::KLU)
  add_library(KLU::KLU INTERFACE IMPORTED)
  set_target_properties(KLU::KLU PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${KLU_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${KLU_LIBRARIES}")
endif()
mark_as_advanced(KLU_INCLUDE_DIR ${KLU_REQUIRED_VARS})
