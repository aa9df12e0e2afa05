# libFuzzer harnesses for the readers of hand-typed and measured input (opt-in, clang):
#   cmake --preset fuzz && cmake --build --preset fuzz && scripts/fuzz.sh
# The whole tree is built with -fsanitize=fuzzer-no-link,address,undefined by the preset;
# each harness links libFuzzer's main.
foreach(target case_yaml contact profile study trace)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE truckopt_design)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
