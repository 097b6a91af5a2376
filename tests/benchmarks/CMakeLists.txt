find_package(benchmark REQUIRED)
add_executable(bench_shape ShapeBenchmark.cpp)
target_link_libraries(bench_shape PRIVATE origamic_core origamic_test_support benchmark::benchmark)

# The GUI thread's share of a rerun: each view's update from a finished card (offscreen Qt).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
add_executable(bench_views ViewsBenchmark.cpp)
target_link_libraries(bench_views PRIVATE origamic_ui origamic_core origamic_test_support Qt6::Widgets benchmark::benchmark)

# The suggestion search on the bunny, 1 and 2 threads (docs/performance.md).
add_executable(bench_suggest SuggestBenchmark.cpp)
target_link_libraries(bench_suggest PRIVATE origamic_core origamic_test_support benchmark::benchmark)

# A light drag's frames in the model view (VTK, GL: run under xvfb-run; docs/performance.md).
add_executable(bench_model_view ModelViewBenchmark.cpp)
target_link_libraries(bench_model_view PRIVATE origamic_ui origamic_core origamic_test_support Qt6::Widgets benchmark::benchmark)
