find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui)
set(CMAKE_AUTOMOC ON)

add_executable(origamic cli/main.cpp cli/SegmentCommand.cpp cli/SegmentCommand.h cli/Arguments.cpp cli/Arguments.h
  cli/GenerateCommand.cpp cli/GenerateCommand.h)
target_include_directories(origamic PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(origamic PRIVATE origamic_core origamic_options Qt6::Core Qt6::Gui)
target_compile_definitions(origamic PRIVATE ORIGAMIC_SAMPLE_MODEL="${ORIGAMIC_SAMPLE_MODEL}")
install(TARGETS origamic RUNTIME DESTINATION bin)
