# Unit tests of the CLI: argument handling, exit codes and help (through the binary), the
# contact sheet.
tessera_add_test(cli_test LABELS unit SOURCES cli_test.cpp contact_sheet_test.cpp
  LIBS tessera_test_support tessera::cli OpenImageIO::OpenImageIO)
# The rasterized preview against the path tracer's first-hit AOVs (label raster).
tessera_add_test(preview_test LABELS raster SOURCES preview_test.cpp LIBS tessera::cli)
target_compile_definitions(preview_test PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
