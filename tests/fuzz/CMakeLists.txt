# Fuzz targets, one per input the program reads (README.md beside this file). With ORIGAMIC_FUZZ (the fuzz
# preset, clang) each is a libFuzzer executable; otherwise the same body is linked with ReplayMain.cpp, and
# either way CTest replays the target's corpus and kept crash inputs once (fuzz_corpus_NAME, seconds).

add_library(origamic_fuzz_bodies STATIC FuzzBodies.cpp FuzzBodies.h)
target_link_libraries(origamic_fuzz_bodies PUBLIC origamic_core origamic_options)

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(broken_dir ${CMAKE_CURRENT_SOURCE_DIR}/../core/mesh/broken)

# origamic_add_fuzz_target(NAME SOURCE LIBRARIES... [REPLAY files...]): fuzz_NAME and its CTest replay of
# corpus/NAME, crashes/NAME (when present) and the extra REPLAY files.
function(origamic_add_fuzz_target name source)
  cmake_parse_arguments(arg "" "" "LIBRARIES;REPLAY" ${ARGN})
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${arg_LIBRARIES} origamic_options)
  if(ORIGAMIC_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${name} PRIVATE ReplayMain.cpp)
  endif()
  set(inputs ${fuzz_dir}/corpus/${name})
  if(EXISTS ${fuzz_dir}/crashes/${name})
    list(APPEND inputs ${fuzz_dir}/crashes/${name})
  endif()
  add_test(NAME fuzz_corpus_${name} COMMAND fuzz_${name} -runs=0 ${inputs} ${arg_REPLAY})
endfunction()

foreach(format obj ply stl off gltf)
  file(GLOB broken_inputs CONFIGURE_DEPENDS ${broken_dir}/*.${format})
  origamic_add_fuzz_target(${format} MeshTarget.cpp LIBRARIES origamic_fuzz_bodies REPLAY ${broken_inputs})
  target_compile_definitions(fuzz_${format} PRIVATE ORIGAMIC_FUZZ_EXTENSION=".${format}")
endforeach()
origamic_add_fuzz_target(project ProjectTarget.cpp LIBRARIES origamic_fuzz_bodies)
origamic_add_fuzz_target(cli_lists CliListsTarget.cpp LIBRARIES origamic_cli)
origamic_add_fuzz_target(svg_checker SvgCheckerTarget.cpp LIBRARIES origamic_svg_checker)
