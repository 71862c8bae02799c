# Peer test against Blender Cycles (docs/peer-cycles.md): the test models, rendered by Tessera
# and by Debian's blender through render_cycles.py, compared region by region. Skipped (reported
# as such by CTest) when blender is not installed.
tessera_add_test(peer_cycles_test LABELS peer-cycles SOURCES peer_cycles_test.cpp peer_cycles_gltf_test.cpp
  LIBS tessera_test_support OpenImageIO::OpenImageIO TIMEOUT 900)
