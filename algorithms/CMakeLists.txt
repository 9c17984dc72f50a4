# algorithms: parameterization, overlay, partition, ism, morph, transfer.
# Depends on kernel only.
add_library(ism_algorithms INTERFACE)
target_link_libraries(ism_algorithms INTERFACE ism_kernel Eigen3::Eigen)
