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

add_executable(gerotor main.cpp)
target_link_libraries(gerotor PRIVATE gerotor_cli_lib)
target_compile_options(gerotor PRIVATE ${GEROTOR_WARNINGS})

# gerotor_cad_export: the CAD part of `gerotor export` (cad_export_module.hpp), a module that the
# command loads with dlopen. gerotor and gerotor_cli_lib do not link gerotor_cad, OpenCASCADE or TBB,
# whose ~20 libraries the dynamic loader would otherwise resolve at every start of every command.
# The module links its own copy of gerotor_core and gerotor_cad (static) and exports only its entry:
# --exclude-libs hides every symbol of those archives, so neither copy of the core can bind to the
# other's (no interposition, no duplicate globals for ASan's ODR check) and each is self-contained.
# Linking the archives into a shared object needs them compiled as position-independent code.
if(TARGET gerotor_cad)
  set_property(TARGET gerotor_core gerotor_cad PROPERTY POSITION_INDEPENDENT_CODE ON)
  add_library(gerotor_cad_export MODULE cad_export_module.cpp)
  target_include_directories(gerotor_cad_export PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(gerotor_cad_export PRIVATE gerotor_cad gerotor_core)
  target_compile_options(gerotor_cad_export PRIVATE ${GEROTOR_WARNINGS})
  target_link_options(gerotor_cad_export PRIVATE LINKER:--exclude-libs,ALL)
  set_target_properties(gerotor_cad_export PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  # The CLI finds the module next to the running executable or, for the test programs that run the
  # command line in their own process, where the build puts it.
  target_sources(gerotor_cli_lib PRIVATE cad_export_loader.cpp)
  target_link_libraries(gerotor_cli_lib PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(gerotor_cli_lib PRIVATE GEROTOR_HAVE_CAD=1
                             GEROTOR_CAD_MODULE_DIR="$<TARGET_FILE_DIR:gerotor_cad_export>"
                             GEROTOR_CAD_MODULE_NAME="$<TARGET_FILE_NAME:gerotor_cad_export>")
  # Whatever builds the command line (gerotor, the test programs) builds the module too.
  add_dependencies(gerotor_cli_lib gerotor_cad_export)
  add_dependencies(gerotor gerotor_cad_export)
endif()
