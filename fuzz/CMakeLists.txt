# libFuzzer targets (issue 15), built only with -DSILO_FUZZ=ON and clang (CC=clang-14 CXX=clang++-14):
# the whole project is then compiled with -fsanitize=fuzzer-no-link,address,undefined, and each target
# links libFuzzer's main. `make fuzz` builds them and runs each for a bounded time on its seed corpus
# (fuzz/corpus/<target>/); docs/hardening.md says how to run them longer and what they found.
foreach(target scene checkpoint store)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene PRIVATE silo_app)
target_link_libraries(fuzz_checkpoint PRIVATE silo_sim)
target_link_libraries(fuzz_store PRIVATE silo_store)
