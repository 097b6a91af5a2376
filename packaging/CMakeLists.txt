# Install rules for everything that goes to <prefix> and the CPack settings of the Debian package
# (`cmake --build --preset release --target package`, or `cpack` in the build tree).
include(GNUInstallDirs)

# Both programs (origamic, origamic-studio) are installed by app/CMakeLists.txt.

# The CLI's sampleModelPath() looks for the bunny at <bindir>/../share/origamic-studio/models.
install(FILES ${ORIGAMIC_SAMPLE_MODEL} DESTINATION ${CMAKE_INSTALL_DATADIR}/origamic-studio/models)
install(FILES origamic-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES io.github.origamic.studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES origamic-studio-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME origamic-studio.xml)
set(ORIGAMIC_ICON_SIZES 16 22 24 32 48 64 128 256 512)
foreach(size IN LISTS ORIGAMIC_ICON_SIZES)
  install(FILES icons/${size}x${size}/origamic-studio.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES icons/origamic-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
set(ORIGAMIC_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/origamic-studio)  # Debian's place: the package's name
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/README.zh-CN.md
        DESTINATION ${ORIGAMIC_DOC_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/README.md DESTINATION ${ORIGAMIC_DOC_DIR} RENAME README.bunny.md)
# Debian's machine-readable copyright file (the program's Apache-2.0 licence, the bunny's origin) and
# the licence's NOTICE, which Apache-2.0 asks redistributions to keep.
install(FILES copyright ${PROJECT_SOURCE_DIR}/NOTICE DESTINATION ${ORIGAMIC_DOC_DIR})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME origamic-studio)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "Origamic Studio")
set(CPACK_PACKAGE_CONTACT "Origamic Studio <dev@origamic.invalid>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "turns 3D models into origamic-architecture pop-up cards")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/packages)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_NAME origamic-studio)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
# dpkg-shlibdeps derives Depends from the libraries the binaries link (Qt 6, VTK, OpenCV, cairo, ...).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, so shlibdeps cannot see them: CJK glyphs for Chinese PDFs, Qt's own translations.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-noto-cjk, qt6-translations-l10n")
# The synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; CPack indents these lines as Debian's control format wants.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION [=[Origamic Studio projects a 3D model (OBJ, PLY, STL, OFF, glTF) onto a 90-degree
card, cuts its silhouette into segments by shading and depth, stacks them as
layers between floor and backdrop, and writes a rigid, printable layout as SVG,
PDF, DXF or PNG. Includes the origamic command-line tool and the Stanford bunny.]=])
include(CPack)
