# libFuzzer targets, one per parser (issue 10, item 16; docs/reliability.md). Configured by the
# top level with -DNASHGRID_FUZZ=ON under clang, which also builds every layer with
# -fsanitize=fuzzer-no-link,address,undefined; scripts/fuzz.sh builds and runs them.
set(nashgrid_fuzz_targets nfg expression scenario checkpoint)
foreach(t ${nashgrid_fuzz_targets})
  add_executable(fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${t}.cc)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_nfg PRIVATE nashgrid_equilibrium)
target_link_libraries(fuzz_expression PRIVATE nashgrid_scenario)
target_link_libraries(fuzz_scenario PRIVATE nashgrid_game)
target_link_libraries(fuzz_checkpoint PRIVATE nashgrid_experiment)
list(TRANSFORM nashgrid_fuzz_targets PREPEND fuzz_)
add_custom_target(fuzz_all DEPENDS ${nashgrid_fuzz_targets})
