# bench_nn: flight MLP latency at batch 1 beside a computed roofline bound, a
# naive dynamic-size Eigen MLP and PyTorch (torch_mlp.py, Debian python3-torch).
add_executable(bench_nn bench_nn.cpp roofline.cpp)
target_link_libraries(bench_nn PRIVATE syncarm_nn syncarm_policy_fixtures benchmark::benchmark
                      Eigen3::Eigen syncarm_warnings)
# -O3, no contraction, like the engine's kernel. The roofline picks its vector
# width at run time (the widest the engine's clones use on this CPU).
target_compile_options(bench_nn PRIVATE -O3 -ffp-contract=off)
if(SYNCARM_NN_ARCH)
  # Same instruction set as a single-ISA engine build (SYNCARM_NN_ARCH set).
  # GCC 12 flags its own AVX-512 intrinsics, inlined from Eigen, as
  # (maybe-)uninitialized (`__m512 __Y = __Y;`): a false positive in system
  # headers, "maybe" at -O2 and certain under ASan's instrumentation.
  target_compile_options(bench_nn PRIVATE -march=${SYNCARM_NN_ARCH} -Wno-maybe-uninitialized
                                          -Wno-uninitialized)
endif()
target_compile_definitions(bench_nn PRIVATE
  SYNCARM_TORCH_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/torch_mlp.py")
