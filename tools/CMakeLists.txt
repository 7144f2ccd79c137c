# Development tools and benchmarks (host only).
add_executable(bcu_tune bcu_tune.cpp)
target_link_libraries(bcu_tune PRIVATE sim_core)
