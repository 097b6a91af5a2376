target_sources(origamic_core PRIVATE CardOutline.h Export.h ExportCommon.h
  CardOutline.cpp ExportCommon.cpp SvgWriter.cpp CairoWriters.cpp DxfWriter.cpp ReportWriter.cpp)
