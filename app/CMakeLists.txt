# app: the `fsci` command line.
add_executable(fsci main.cpp)
target_link_libraries(fsci PRIVATE fsci::coupling)
fsci_warnings(fsci)
