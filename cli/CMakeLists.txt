# gerotor: the command-line face over gerotor_core. The shipped example design is embedded so that
# `gerotor analyze` with no argument works anywhere.
set(GEROTOR_DEFAULT_DESIGN_FILE ${PROJECT_SOURCE_DIR}/examples/aerospace-fuel-pump.json)
file(READ ${GEROTOR_DEFAULT_DESIGN_FILE} GEROTOR_DEFAULT_DESIGN_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GEROTOR_DEFAULT_DESIGN_FILE})
configure_file(default_design.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_design.cpp @ONLY)

add_library(gerotor_cli_lib STATIC
  command_table.cpp
  commands.cpp
  design_commands.cpp
  exploration_commands.cpp
  support.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_design.cpp
)
target_include_directories(gerotor_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gerotor_cli_lib PUBLIC gerotor_core PRIVATE CLI11::CLI11)
target_compile_options(gerotor_cli_lib PRIVATE ${GEROTOR_WARNINGS})
if(TARGET gerotor_cad)
  target_link_libraries(gerotor_cli_lib PRIVATE gerotor_cad)
  target_compile_definitions(gerotor_cli_lib PRIVATE GEROTOR_HAVE_CAD=1)
endif()

add_executable(gerotor main.cpp)
target_link_libraries(gerotor PRIVATE gerotor_cli_lib)
target_compile_options(gerotor PRIVATE ${GEROTOR_WARNINGS})
