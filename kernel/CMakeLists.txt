# kernel: numbers, exact predicates, the mesh and surface-point value types, IO,
# topology queries. Depends on nothing else of the project.
add_library(ism_kernel STATIC
  predicates.cpp
  topology.cpp
  mesh.cpp
  mutual_tessellation.cpp
  exact_det.cpp
  pass_team.cpp
  rounded_mean.cpp
  bounded_real.cpp
  map_place.cpp
  surface_point.cpp
  boundary_loops.cpp
  mesh_hash.cpp
  io/map_file.cpp
  io/map_file_binary.cpp
  face_barycentric.cpp
  torus_chart.cpp
  io/read_file.cpp
  io/read_mesh.cpp
  io/write_mesh.cpp
  io/write_gltf_morph.cpp
  io/write_png.cpp
  io/write_pfm.cpp
  io/read_obj.cpp
  io/read_obj_texture.cpp
  io/read_off.cpp
  io/read_ply.cpp
  io/read_stl.cpp
  io/soup_builder.cpp
  io/text_scanner.cpp
)
target_include_directories(ism_kernel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ism_kernel PUBLIC CGAL::CGAL PRIVATE TinyGLTF::TinyGLTF PNG::PNG ism_warnings)

# The error-free transformations (kernel/error_free.h) are exact only without fused
# multiply-adds the compiler invents (GCC contracts by default where the target has FMA).
set_source_files_properties(rounded_mean.cpp bounded_real.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
