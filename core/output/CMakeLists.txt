target_sources(origamic_core PRIVATE CardOutline.h Export.h ExportCommon.h
  CairoDrawing.h AssemblyPage.cpp
  CardOutline.cpp ExportCommon.cpp SvgWriter.cpp CairoWriters.cpp DxfWriter.cpp ReportWriter.cpp)
