find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes from Debian's libcgal-demo (shared/DATA.md); scripts/setup.sh installs the package,
# and configure unpacks the few meshes the tests use. They are never committed.
set(ORIGAMIC_CGAL_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz")
# The animals past elk are for the benchmarks' pipeline per model of docs/results.md (issue 14).
set(ORIGAMIC_TEST_MESHES cow.off elephant.off dino.off pig.off bunny00.off bull.off diplodocus.off elk.off
    bear.off camel.off lion.off triceratops.off armadillo.off bear_bis.off ChineseDragon-10kv.off)
set(missing_meshes FALSE)
foreach(m IN LISTS ORIGAMIC_TEST_MESHES)
  if(NOT EXISTS "${ORIGAMIC_TEST_MESH_DIR}/${m}")
    set(missing_meshes TRUE)
  endif()
endforeach()
if(EXISTS "${ORIGAMIC_CGAL_ARCHIVE}" AND missing_meshes)
  file(MAKE_DIRECTORY "${ORIGAMIC_TEST_MESH_DIR}")
  set(members "")
  foreach(m IN LISTS ORIGAMIC_TEST_MESHES)
    list(APPEND members "data/meshes/${m}")
  endforeach()
  execute_process(COMMAND tar -xzf "${ORIGAMIC_CGAL_ARCHIVE}" -C "${ORIGAMIC_TEST_MESH_DIR}"
                          --strip-components=2 ${members}
                  RESULT_VARIABLE untar_result)
  if(NOT untar_result EQUAL 0)
    message(FATAL_ERROR "Could not unpack the test meshes from ${ORIGAMIC_CGAL_ARCHIVE}")
  endif()
endif()
if(NOT EXISTS "${ORIGAMIC_TEST_MESH_DIR}/cow.off")
  message(WARNING "Test meshes missing in ${ORIGAMIC_TEST_MESH_DIR}: install libcgal-demo "
                  "(scripts/setup.sh does); the real-mesh tests will fail.")
endif()

# origamic_add_test(NAME SOURCES...): one GoogleTest program, its cases registered with CTest.
function(origamic_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE origamic_core origamic_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "ORIGAMIC_TEST_MESH_DIR=${ORIGAMIC_TEST_MESH_DIR}")
endfunction()

add_library(origamic_test_support INTERFACE)
target_include_directories(origamic_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(origamic_test_support INTERFACE
  ORIGAMIC_SAMPLE_MODEL="${ORIGAMIC_SAMPLE_MODEL}"
  ORIGAMIC_TEST_MESH_DIR="${ORIGAMIC_TEST_MESH_DIR}"
  ORIGAMIC_BROKEN_MESH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/core/mesh/broken"
  ORIGAMIC_CLI="$<TARGET_FILE:origamic>")

add_subdirectory(core)
add_subdirectory(app)
if(ORIGAMIC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
add_subdirectory(checker)
add_subdirectory(fuzz)
add_subdirectory(ui)
add_subdirectory(e2e)
add_subdirectory(i18n)
add_subdirectory(limits)
add_subdirectory(package)
