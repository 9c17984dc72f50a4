# validation: exact certificates that return reports and never compile out.
# Depends on kernel and algorithms.
add_library(ism_validation INTERFACE)
target_link_libraries(ism_validation INTERFACE ism_algorithms)
