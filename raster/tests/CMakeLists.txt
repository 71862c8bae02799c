# Tests of tessera::raster (label raster): coverage, attributes and operation counts of both
# traversals, shared-edge partition of meshes.
tessera_add_test(raster_test LABELS raster unit SOURCES raster_test.cpp LIBS tessera::raster)
