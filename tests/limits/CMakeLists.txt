# Tools for the limits a user can hit (docs/reliability.md), run by hand: not CTest tests.
add_executable(make_big_mesh MakeBigMesh.cpp)
target_link_libraries(make_big_mesh PRIVATE origamic_core)
