# Google Benchmark programs: speed is measured here, never asserted by tests.
add_executable(gerotor_bench bench_geometry.cpp bench_contact.cpp bench_films.cpp bench_dynamics.cpp)
target_link_libraries(gerotor_bench PRIVATE gerotor_core benchmark::benchmark)
target_compile_options(gerotor_bench PRIVATE ${GEROTOR_WARNINGS})
target_compile_definitions(gerotor_bench PRIVATE GEROTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# The tests' design family (tests/test_designs.hpp, which draws on the core's private random stream).
target_include_directories(gerotor_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/core/src)

if(TARGET gerotor_cad)
  add_executable(gerotor_cad_bench bench_cad.cpp)
  target_link_libraries(gerotor_cad_bench PRIVATE gerotor_cad benchmark::benchmark)
  target_compile_definitions(gerotor_cad_bench PRIVATE GEROTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endif()
