# Google Benchmark programs: speed is measured here, never asserted by tests.
add_executable(gerotor_bench bench_geometry.cpp)
target_link_libraries(gerotor_bench PRIVATE gerotor_core benchmark::benchmark)
target_compile_options(gerotor_bench PRIVATE ${GEROTOR_WARNINGS})
target_compile_definitions(gerotor_bench PRIVATE GEROTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

if(TARGET gerotor_cad)
  add_executable(gerotor_cad_bench bench_cad.cpp)
  target_link_libraries(gerotor_cad_bench PRIVATE gerotor_cad benchmark::benchmark)
  target_compile_definitions(gerotor_cad_bench PRIVATE GEROTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endif()
