# libFuzzer target (clang only): the design reader, the whole analysis of valid designs, the sweep-axis,
# shard and bounds parsers, the shard files of `gerotor merge`. ctest runs it for a bounded time on the
# seed corpus (examples/, tests/data/ and seeds/: one shard file of each kind).
add_executable(fuzz_inputs fuzz_inputs.cpp)
target_link_libraries(fuzz_inputs PRIVATE gerotor_core)
target_compile_options(fuzz_inputs PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_inputs PRIVATE -fsanitize=fuzzer)
set(GEROTOR_FUZZ_SECONDS 60 CACHE STRING "how long the fuzz test runs")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME fuzz_inputs
         COMMAND fuzz_inputs -max_total_time=${GEROTOR_FUZZ_SECONDS} -max_len=8192 -timeout=20 -rss_limit_mb=2048
                 -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/corpus ${PROJECT_SOURCE_DIR}/examples
                 ${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_CURRENT_SOURCE_DIR}/seeds ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
math(EXPR GEROTOR_FUZZ_TIMEOUT "${GEROTOR_FUZZ_SECONDS} + 300")
set_tests_properties(fuzz_inputs PROPERTIES LABELS fuzz TIMEOUT ${GEROTOR_FUZZ_TIMEOUT})

# The comparison-data importer (CSV/JSON columns, mapping, error metrics); seeds in import_corpus/.
add_executable(fuzz_import fuzz_import.cpp)
target_link_libraries(fuzz_import PRIVATE gerotor_core)
target_compile_options(fuzz_import PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_import PRIVATE -fsanitize=fuzzer)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/import_corpus)
add_test(NAME fuzz_import
         COMMAND fuzz_import -max_total_time=${GEROTOR_FUZZ_SECONDS} -max_len=8192 -timeout=20 -rss_limit_mb=2048
                 -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/import_corpus ${CMAKE_CURRENT_SOURCE_DIR}/import_corpus
                 ${CMAKE_CURRENT_SOURCE_DIR}/import_regressions)
set_tests_properties(fuzz_import PROPERTIES LABELS fuzz TIMEOUT ${GEROTOR_FUZZ_TIMEOUT})
