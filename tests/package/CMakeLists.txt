# The Debian package end to end: cpack builds it, dpkg installs it, the installed tool makes a card from
# the installed bunny, dpkg purges it. It changes the system, so it needs root (skipped otherwise) and
# runs alone: RUN_SERIAL within this ctest, a flock on /tmp against ctest runs of other build trees.
# A sanitizer build is no package to install: its binaries need the sanitizer runtime and its options,
# which the test's clean environment (env -i) drops, so LeakSanitizer fails the installed tool on
# fontconfig's leaks. The package is tested from the dev and release builds.
if(ORIGAMIC_SANITIZE)
  message(STATUS "package.deb not registered: sanitizer build")
  return()
endif()
set(ORIGAMIC_PACKAGE_BINARIES origamic)
if(TARGET origamic-studio)
  list(APPEND ORIGAMIC_PACKAGE_BINARIES origamic-studio)
endif()
string(REPLACE ";" "," ORIGAMIC_PACKAGE_BINARIES "${ORIGAMIC_PACKAGE_BINARIES}")
add_test(NAME package.deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_CPACK_COMMAND}
                 ${CMAKE_BINARY_DIR}/CPackConfig.cmake ${PROJECT_VERSION} ${ORIGAMIC_PACKAGE_BINARIES})
set_tests_properties(package.deb PROPERTIES LABELS package RUN_SERIAL TRUE SKIP_RETURN_CODE 77 TIMEOUT 300)
