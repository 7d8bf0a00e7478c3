# The compiled example of library use (examples/library_use.cpp): only gerotor_core, as a user's
# program would link it. ctest checks its numbers against the CLI (tests/CMakeLists.txt).
add_executable(gerotor_library_use library_use.cpp)
target_link_libraries(gerotor_library_use PRIVATE gerotor_core)
target_compile_options(gerotor_library_use PRIVATE ${GEROTOR_WARNINGS})
