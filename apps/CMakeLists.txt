foreach(app sph_run)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE sph::sph CLI11::CLI11 fmt::fmt)
endforeach()
