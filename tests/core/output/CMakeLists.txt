origamic_add_test(test_output OutlineTest.cpp ExportTest.cpp InkscapeTest.cpp)
# The DXF and JSON read-back use dime and nlohmann directly, the PNG comparison with Inkscape cairo;
# core keeps them PRIVATE.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OUTPUT_TEST_DIME REQUIRED IMPORTED_TARGET dime)
set_property(TARGET PkgConfig::OUTPUT_TEST_DIME PROPERTY INTERFACE_COMPILE_OPTIONS "")  # as in core/CMakeLists.txt
pkg_check_modules(OUTPUT_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(test_output PRIVATE nlohmann_json::nlohmann_json PkgConfig::OUTPUT_TEST_DIME
                      PkgConfig::OUTPUT_TEST_CAIRO origamic_svg_checker)

# Every DXF we write, read back by ezdxf (Debian's python3-ezdxf, so Debian's /usr/bin/python3, not a
# python3 earlier on PATH): layers, millimetres, each fold of the report and each cut of the SVG.
add_test(NAME output.dxf_read_back_by_ezdxf
         COMMAND /bin/sh -c "if [ ! -x /usr/bin/python3 ]; then echo 'SKIP: /usr/bin/python3 is missing (Debian package python3)'; exit 77; fi; exec /usr/bin/python3 \"$0\" \"$@\""
                 ${CMAKE_CURRENT_SOURCE_DIR}/dxf_readback.py $<TARGET_FILE:origamic> ${CMAKE_CURRENT_BINARY_DIR}/dxf_readback
                 bunny=${ORIGAMIC_SAMPLE_MODEL} pig=${ORIGAMIC_TEST_MESH_DIR}/pig.off@+y,+z
                 dino=${ORIGAMIC_TEST_MESH_DIR}/dino.off@+y,+x)
set_tests_properties(output.dxf_read_back_by_ezdxf PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS output)
