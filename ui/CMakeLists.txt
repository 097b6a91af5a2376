# origamic_ui: Qt widgets of the studio. VTK stays PRIVATE: public headers only forward-declare it.
# Debian's VTK Qt module is built for Qt 5, so VTK is hosted in a plain QOpenGLWidget instead and the
# VTK components are listed explicitly (without them find_package drags in GUISupportQt / Qt 5).
# InteractionStyle is not asked for as a component: through FiltersExtraction that would find MPI, whose
# find module needs language C. Its imported target exists anyway (VTK imports every module's target), so
# below its library file is linked (the target itself would pull in VTK::mpi) and the module auto-initialised.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMath CommonTransforms
             FiltersCore FiltersSources RenderingCore RenderingOpenGL2 RenderingUI)
if(NOT TARGET VTK::InteractionStyle)
  message(FATAL_ERROR "VTK has no InteractionStyle module (Debian package libvtk9-dev)")
endif()

# origamic_locale: what both programs share and the command line may link (QtCore only): the language,
# the printed card's words, what holds each layer, the bundled sample's place.
add_library(origamic_locale STATIC
  locale/Language.h locale/Language.cpp
  locale/PrintTexts.h locale/PrintTexts.cpp
  locale/BundledSample.h locale/BundledSample.cpp
  locale/HoldTexts.h locale/HoldTexts.cpp
  locale/Plurals.h locale/Plurals.cpp
  locale/Lengths.h locale/Lengths.cpp)
target_include_directories(origamic_locale PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(origamic_locale PUBLIC origamic_core origamic_options Qt6::Core)
target_compile_definitions(origamic_locale PRIVATE ORIGAMIC_SAMPLE_MODEL="${ORIGAMIC_SAMPLE_MODEL}")

add_library(origamic_ui STATIC
  vtk/VtkOpenGLWidget.h vtk/VtkOpenGLWidget.cpp
  views/ModelLightView.h views/ModelLightView.cpp
  views/CardPictures.h views/CardPictures.cpp
  views/SegmentCanvas.h views/SegmentCanvas.cpp
  views/LayoutView.h views/LayoutView.cpp
  views/ParametersPanel.h views/ParametersPanel.cpp
  views/VerticalScrollArea.h
  document/Parameters.h document/Parameters.cpp
  document/StudioDocument.h document/StudioDocument.cpp
  document/PipelineRunner.h document/PipelineRunner.cpp
  document/ProjectFile.h document/ProjectFile.cpp
  document/FileLoad.h document/FileLoad.cpp
  commands/DocumentCommands.h commands/DocumentCommands.cpp
  window/SettingsKeys.h
  window/MainWindow.h window/MainWindow.cpp
  window/Studio.h window/Studio.cpp
  views/LayerGraphView.h views/LayerGraphView.cpp
  views/TeachingPanel.h views/TeachingPanel.cpp
  views/LinkageDiagram.h views/LinkageDiagram.cpp
  graph/LayerGraphModel.h graph/LayerGraphModel.cpp
  graph/LayeredLayout.h graph/LayeredLayout.cpp
  commands/GraphEditCommand.h commands/GraphEditCommand.cpp
  views/PopupPreview.h views/PopupPreview.cpp
  views/SuggestionsPanel.h views/SuggestionsPanel.cpp)
set_target_properties(origamic_ui PROPERTIES AUTOMOC ON)
target_include_directories(origamic_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(origamic_ui
  PUBLIC origamic_core origamic_locale origamic_options Qt6::Widgets Qt6::OpenGLWidgets
  PRIVATE Qt6::OpenGL ${VTK_LIBRARIES} $<TARGET_FILE:VTK::InteractionStyle>)
# Every render window interactor asks VTK's object factory for its default style at construction:
# with InteractionStyle registered it gets one instead of a warning on stderr at each start.
vtk_module_autoinit(TARGETS origamic_ui MODULES ${VTK_LIBRARIES} VTK::InteractionStyle)
