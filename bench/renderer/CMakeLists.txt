# Displacement benchmark: tessellate + displace a 10k-face control mesh to >= 2 M
# triangles, build the Embree BVH, report throughput and memory (--json for machine output).
add_executable(bench_displacement bench_displacement.cpp)
target_link_libraries(bench_displacement PRIVATE tessera::renderer tessera::geometry tessera::embree)
tessera_warnings(bench_displacement)

# Generator of the height maps in scenes/assets (run: make_displacement_assets scenes/assets).
add_executable(make_displacement_assets make_displacement_assets.cpp)
target_link_libraries(make_displacement_assets PRIVATE tessera::geometry OpenImageIO::OpenImageIO)
tessera_warnings(make_displacement_assets)

# Renders docs/displacement.png from scenes/displacement.json (until the scene parser reads the
# subdivision keys itself): render_displacement_doc scenes/displacement.json docs/displacement.png
add_executable(render_displacement_doc render_displacement_doc.cpp)
target_link_libraries(render_displacement_doc PRIVATE tessera::renderer tessera::geometry)
tessera_warnings(render_displacement_doc)
