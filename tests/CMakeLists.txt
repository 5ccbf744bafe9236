# hstsim_add_gtest(NAME SOURCES a.cpp ... [LIBS ...] [LABELS ...])
# Labels: "unit" (fast), "validation" (physics against references, default suite),
# "long" (long validations, excluded by default: ctest -L long runs them).
function(hstsim_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  # One translation unit per test executable: a test source spends most of its compile parsing the
  # project's headers and instantiating the same templates, so sources compiled together pay it
  # once (the default suite's build is most of its time on a 2-core machine).
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  # A source that replaces the global operator new (the allocation counters) stays a unit of its
  # own: inlined into the tests' unit, GCC would pair its malloc/free against new/delete.
  foreach(src ${T_SOURCES})
    file(STRINGS ${src} replaces_new REGEX "operator new")
    if(replaces_new)
      set_source_files_properties(${src} TARGET_DIRECTORY ${name} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endforeach()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main hstsim_project_options)
  target_compile_definitions(${name} PRIVATE
    HSTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HSTSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  # The contact-table cache (coupling/wheel_rail/table_cache.hpp) of the tests lives in the build
  # tree, not in the user's ~/.cache: tests stay hermetic, and `rm -rf build/test-cache` clears it.
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "HSTSIM_CACHE_DIR=${PROJECT_BINARY_DIR}/test-cache"
                       DISCOVERY_TIMEOUT 60)
endfunction()

# Every folder here with a CMakeLists.txt is a test folder.
file(GLOB HSTSIM_TEST_SUBDIRS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(TRANSFORM HSTSIM_TEST_SUBDIRS REPLACE "/CMakeLists.txt$" "")
list(SORT HSTSIM_TEST_SUBDIRS)
foreach(dir ${HSTSIM_TEST_SUBDIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The include directions written in docs/architecture.md.
add_test(NAME include_directions COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-includes.sh)
set_tests_properties(include_directions PROPERTIES LABELS unit)
