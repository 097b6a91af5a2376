# origamic_core: the Qt-free pipeline. VTK, OpenCV and Boost are PRIVATE: no public header names them.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
             FiltersCore IOCore IOGeometry IOPLY jsoncpp)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(DIME REQUIRED IMPORTED_TARGET dime)
# Debian's dime.pc carries its own build's flags (-g -O2 …): they came after the build type's -O3
# and compiled the whole core at -O2, unvectorised. Only its include path is wanted.
set_property(TARGET PkgConfig::DIME PROPERTY INTERFACE_COMPILE_OPTIONS "")

add_library(origamic_core STATIC)
target_include_directories(origamic_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(origamic_core
  PUBLIC origamic_options
  PRIVATE ${VTK_LIBRARIES} ${OpenCV_LIBS} Boost::graph Eigen3::Eigen nlohmann_json::nlohmann_json
          PkgConfig::CAIRO PkgConfig::DIME)
target_compile_definitions(origamic_core PUBLIC ORIGAMIC_VERSION="${PROJECT_VERSION}")
# A Debug build (the dev preset) keeps the core at the -O2 its test suite has always run at: dime's
# flags gave it that until they were dropped above.
target_compile_options(origamic_core PRIVATE $<$<CONFIG:Debug>:-O2>)

# Stages in the order data flows.
add_subdirectory(common)
add_subdirectory(mesh)
add_subdirectory(projection)
add_subdirectory(shape)
add_subdirectory(layers)
add_subdirectory(layout)
add_subdirectory(stability)
add_subdirectory(refinement)
add_subdirectory(popup)
add_subdirectory(output)
add_subdirectory(pipeline)
add_subdirectory(suggest)
add_subdirectory(project)

vtk_module_autoinit(TARGETS origamic_core MODULES ${VTK_LIBRARIES})
