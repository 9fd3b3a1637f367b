add_executable(sph_bench sph_bench.cpp)
target_link_libraries(sph_bench PRIVATE sph::sph CLI11::CLI11 fmt::fmt)
