# validation: exact certificates that return reports and never compile out. They use
# only the kernel's predicates and queries, never the code that built what they check.
add_library(ism_validation STATIC
  chart_certificate.cpp
  embedding_certificate.cpp
  partition_certificate.cpp
  map_certificate.cpp
)
# Linked to the kernel only, so the build enforces their independence.
target_link_libraries(ism_validation PUBLIC ism_kernel PRIVATE nlohmann_json::nlohmann_json ism_warnings)
