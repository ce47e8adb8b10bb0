# Google Benchmark kernels (not tests): ./build/bench/heartloop_benchmarks
find_package(benchmark REQUIRED)
add_executable(heartloop_benchmarks
  circulation_benchmark.cc image_comparison_benchmark.cc)
heartloop_setup_dealii_target(heartloop_benchmarks)
target_link_libraries(heartloop_benchmarks heartloop_circulation heartloop_render
                      benchmark::benchmark_main)

# Memory bandwidth (STREAM copy and triad), the limit of memory-bound kernels:
# ./build/bench/stream_benchmark
add_executable(stream_benchmark stream_benchmark.cc)
heartloop_setup_plain_target(stream_benchmark)
target_link_libraries(stream_benchmark benchmark::benchmark_main)

# The TTP06 ionic kernels, free of deal.II:
# ./build/bench/heartloop_ionic_benchmarks
add_executable(heartloop_ionic_benchmarks ionic_benchmark.cc)
heartloop_setup_plain_target(heartloop_ionic_benchmarks)
target_link_libraries(heartloop_ionic_benchmarks heartloop_ionic benchmark::benchmark_main)

# One monodomain step on the Niederer slab; MPI, so its own main:
# ./build/bench/monodomain_benchmark (or under mpirun -np 2).
add_executable(monodomain_benchmark monodomain_benchmark.cc)
heartloop_setup_dealii_target(monodomain_benchmark)
target_link_libraries(monodomain_benchmark heartloop_verification benchmark::benchmark)

# RDQ18-ANN forward Euler steps on 100k points:
# ./build/bench/heartloop_activation_benchmarks
add_executable(heartloop_activation_benchmarks activation_benchmark.cc)
heartloop_setup_dealii_target(heartloop_activation_benchmarks)
target_link_libraries(heartloop_activation_benchmarks heartloop_activation benchmark::benchmark_main)

# Guccione and active stress, one quadrature point per call:
# ./build/bench/heartloop_material_benchmarks
add_executable(heartloop_material_benchmarks material_benchmark.cc)
heartloop_setup_dealii_target(heartloop_material_benchmarks)
target_link_libraries(heartloop_material_benchmarks heartloop_mechanics_material
                      benchmark::benchmark_main)

# Mechanics assembly and one Newton solve on a box (MPI, own main):
# ./build/bench/mechanics_benchmark (or under mpirun -np 2).
add_executable(mechanics_benchmark mechanics_benchmark.cc)
heartloop_setup_dealii_target(mechanics_benchmark)
target_link_libraries(mechanics_benchmark heartloop_mechanics benchmark::benchmark)
