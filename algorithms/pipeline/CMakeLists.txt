# pipeline: the stages of a map in order, with the validation layer wired in. The one
# room of algorithms/ that sits above validation/ (see map_pipeline.h).
add_library(ism_pipeline STATIC
  base_domain_map.cpp
  certified_partition.cpp
  map_pipeline.cpp
)
target_link_libraries(ism_pipeline PUBLIC ism_algorithms ism_validation PRIVATE nlohmann_json::nlohmann_json ism_warnings)
