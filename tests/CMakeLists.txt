# GoogleTest suite; one file per core area, plus the CLI. Labels: "unit" (fast, always) and "cli".
include(GoogleTest)

add_executable(gerotor_tests
  test_validation.cpp
  test_check.cpp
  test_profile.cpp
  test_chambers.cpp
  test_analysis.cpp
  test_design_io.cpp
  test_parameters.cpp
  test_file_io.cpp
  test_golden.cpp
  test_data_import.cpp
  test_cli.cpp
  test_ports.cpp
  test_port_overlap.cpp
  test_flow.cpp
  test_sweep.cpp
  test_torque.cpp
  test_nsga2.cpp
  test_study_evaluation.cpp
  test_map.cpp
  test_tolerance.cpp
  test_optimize.cpp
  test_study_cli.cpp
  test_design_identities.cpp
  test_svg.cpp
  test_parsers.cpp
  test_part_set.cpp
  test_study_summary.cpp
  test_face_models.cpp
  test_contact.cpp
  test_reynolds.cpp
  test_face_film.cpp
  test_fluid.cpp
  test_chamber_dynamics.cpp
  test_journal_bearing.cpp
)
target_link_libraries(gerotor_tests PRIVATE gerotor_core gerotor_cli_lib GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_options(gerotor_tests PRIVATE ${GEROTOR_WARNINGS})
target_compile_definitions(gerotor_tests PRIVATE
  GEROTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  GEROTOR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# The library's private headers (core/src/gerotor/, e.g. random.hpp), which the tests use as well.
target_include_directories(gerotor_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
gtest_discover_tests(gerotor_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

if(TARGET gerotor_cad_export)
  # The CLI's export runs in its CAD module: test_cli.cpp runs it in-process, loads the module itself,
  # and offers the command a stand-in module of another interface version.
  add_library(gerotor_fake_cad_module MODULE fake_cad_module.cpp)
  add_dependencies(gerotor_tests gerotor_fake_cad_module)
  target_compile_definitions(gerotor_tests PRIVATE GEROTOR_HAVE_CAD=1
    GEROTOR_CAD_MODULE_FILE="$<TARGET_FILE:gerotor_cad_export>"
    GEROTOR_FAKE_CAD_MODULE="$<TARGET_FILE:gerotor_fake_cad_module>")
  target_link_libraries(gerotor_tests PRIVATE ${CMAKE_DL_LIBS})
endif()

if(TARGET gerotor_cad)
  add_executable(gerotor_cad_tests test_cad.cpp)
  target_link_libraries(gerotor_cad_tests PRIVATE gerotor_cad GTest::gtest_main)
  target_include_directories(gerotor_cad_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)  # private headers (random.hpp)
  target_compile_definitions(gerotor_cad_tests PRIVATE GEROTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  gtest_discover_tests(gerotor_cad_tests PROPERTIES LABELS cad DISCOVERY_TIMEOUT 60)
  add_test(NAME cli_export_step COMMAND gerotor export --step ${CMAKE_CURRENT_BINARY_DIR}/export-test.step --angle 10)
  set_tests_properties(cli_export_step PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "Wrote .*export-test.step")
  # A chordal deviation below the range for the part (1e-5 of its 40 mm) is refused by rule, exit 1,
  # no file: not an abort on OpenCASCADE's exception.
  add_test(NAME cli_export_tiny_chordal_refused
           COMMAND sh -c "rm -f \"$1\"; out=$(\"$0\" export --stl \"$1\" --chordal 1e-9 2>&1); rc=$?; echo \"$out\"; echo \"exit $rc\"
                          test $rc -eq 1 && test ! -e \"$1\" &&
                          echo \"$out\" | grep -q '^error: stl_chordal_deviation: chordal deviation 1e-09 mm is outside 0.0004 to 0.4 mm'"
                   $<TARGET_FILE:gerotor> ${CMAKE_CURRENT_BINARY_DIR}/export-tiny.stl)
  # The aerospace pump scaled by 200 (R2 = 3 m, 8 m across) at the default deviation, which scales
  # with it (0.8 mm: ~4.6 k triangles in ~1 s; the fixed 0.01 mm took 30-85 s and up to 2.9 GB).
  add_test(NAME cli_export_huge_design_default_chordal
           COMMAND sh -c "rm -f \"$1\"; ulimit -v 2000000; out=$(\"$0\" export \"$2\" --stl \"$1\" 2>&1); rc=$?; echo \"$out\"
                          echo \"exit $rc\"; test $rc -eq 0 && test -s \"$1\" && echo \"$out\" | grep -q 'chordal deviation 0.8 mm'"
                   $<TARGET_FILE:gerotor> ${CMAKE_CURRENT_BINARY_DIR}/export-huge.stl
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/aerospace-fuel-pump-x200.json)
  set_tests_properties(cli_export_huge_design_default_chordal PROPERTIES TIMEOUT 30)
  # Every CAD output written while the disk "fills up" (a 16 kB file size limit, SIGXFSZ ignored: the
  # writes fail with EFBIG) exits 1 and leaves the existing file byte-identical, with no *.saving left.
  add_test(NAME cli_export_failed_write_keeps_old_file
           COMMAND sh -c "d=\"$1\"; rm -rf \"$d\"; mkdir -p \"$d\"; status=0
                          for format in step iges stl dxf svg; do
                            printf 'the previous export\\n' > \"$d/out.$format\"; cp \"$d/out.$format\" \"$d/before\"
                            (trap '' XFSZ; ulimit -f 32; \"$0\" export --$format \"$d/out.$format\" >/dev/null); rc=$?
                            echo \"$format: exit $rc\"; test $rc -eq 1 || status=1
                            cmp \"$d/before\" \"$d/out.$format\" || status=1
                            if ls \"$d\" | grep saving; then status=1; fi
                          done; exit $status"
                   $<TARGET_FILE:gerotor> ${CMAKE_CURRENT_BINARY_DIR}/export-failed-write)
  # The CAD module not found (here: named by GEROTOR_CAD_MODULE, not there) is a message and exit 1, no
  # crash and no file; the binary's own look-up (next to it) is what every export test above uses.
  add_test(NAME cli_export_without_module_exit_1
           COMMAND sh -c "rm -f \"$1\"; out=$(GEROTOR_CAD_MODULE=/nonexistent/module.so \"$0\" export --svg \"$1\" 2>&1); rc=$?
                          echo \"$out\"; echo \"exit $rc\"; test $rc -eq 1 && test ! -e \"$1\" &&
                          echo \"$out\" | grep -q '^error: export: the CAD module /nonexistent/module.so could not be loaded: '"
                   $<TARGET_FILE:gerotor> ${CMAKE_CURRENT_BINARY_DIR}/export-without-module.svg)
  set_tests_properties(cli_export_tiny_chordal_refused cli_export_huge_design_default_chordal
                       cli_export_failed_write_keeps_old_file cli_export_without_module_exit_1 PROPERTIES LABELS cli)
endif()

# Every command but export starts without OpenCASCADE and TBB: the gerotor binary links none of their
# libraries (export loads them with its CAD module). ldd must have listed the C library.
add_test(NAME cli_gerotor_links_no_opencascade
         COMMAND sh -c "libraries=$(ldd \"$0\") || exit 1; echo \"$libraries\"; echo \"$libraries\" | grep -q 'libc\\.so' || exit 1
                        ! echo \"$libraries\" | grep -E 'libTK|libtbb'"
                 $<TARGET_FILE:gerotor>)
set_tests_properties(cli_gerotor_links_no_opencascade PROPERTIES LABELS cli)

# The CLI binary itself, as a user runs it: the exact exit code and what it prints.
add_test(NAME cli_analyze_default COMMAND gerotor analyze)
set_tests_properties(cli_analyze_default PROPERTIES PASS_REGULAR_EXPRESSION "displacement +[0-9.]+ cm3/rev")
add_test(NAME cli_check_example COMMAND gerotor check ${PROJECT_SOURCE_DIR}/examples/automotive-lube-pump.json)
set_tests_properties(cli_check_example PROPERTIES PASS_REGULAR_EXPRESSION "^valid: ")
add_test(NAME cli_invalid_design_exit_2
         COMMAND sh -c "\"$0\" check \"$1\" 2>/dev/null; test $? -eq 2"
                 $<TARGET_FILE:gerotor> ${CMAKE_CURRENT_SOURCE_DIR}/data/invalid-overlapping-arcs.json)
add_test(NAME cli_missing_file_exit_1
         COMMAND sh -c "\"$0\" check /nonexistent/design.json 2>/dev/null; test $? -eq 1" $<TARGET_FILE:gerotor>)
# The contact report of an example, and invalid contact settings refused with exit 2.
add_test(NAME cli_analyze_contact COMMAND gerotor analyze ${PROJECT_SOURCE_DIR}/examples/automotive-lube-pump.json --contact)
set_tests_properties(cli_analyze_contact PROPERTIES
                     PASS_REGULAR_EXPRESSION "peak pressure p0, max +[0-9.]+ MPa at [0-9.]+ deg.*WRPF p0\\*\\|v_s\\| max / mean +[0-9.]+ / [0-9.]+ MPa.m/s")
add_test(NAME cli_analyze_contact_and_torques_exit_2
         COMMAND sh -c "\"$0\" analyze --contact --torques 2>/dev/null; test $? -eq 2" $<TARGET_FILE:gerotor>)
set_tests_properties(cli_analyze_default cli_check_example cli_invalid_design_exit_2 cli_missing_file_exit_1
                     cli_analyze_contact cli_analyze_contact_and_torques_exit_2 PROPERTIES LABELS cli)

# Output that cannot be written is an I/O error (exit 1), never a silent success or a SIGPIPE death
# (141): a reader that closes the pipe early, and help text sent to a full disk.
add_test(NAME cli_closed_pipe_exit_1
         COMMAND bash -c "\"$0\" analyze --json 2>/dev/null | head -c 1 >/dev/null; test \${PIPESTATUS[0]} -eq 1"
                 $<TARGET_FILE:gerotor>)
add_test(NAME cli_help_to_full_disk_exit_1
         COMMAND sh -c "\"$0\" --help >/dev/full 2>/dev/null; test $? -eq 1" $<TARGET_FILE:gerotor>)
# Reading a device or a FIFO without a writer ends at once with a message, never hangs.
add_test(NAME cli_device_and_fifo_inputs_end
         COMMAND sh -c "\"$0\" check /dev/zero 2>/dev/null; test $? -eq 1 || exit 1; f=$(mktemp -u); mkfifo \"$f\"; \"$0\" check \"$f\" 2>/dev/null; s=$?; rm -f \"$f\"; test $s -eq 2"
                 $<TARGET_FILE:gerotor>)
set_tests_properties(cli_closed_pipe_exit_1 cli_help_to_full_disk_exit_1 cli_device_and_fifo_inputs_end
                     PROPERTIES LABELS cli TIMEOUT 20)

# Every SVG the CLI writes parses and renders (librsvg's rsvg-convert) to a non-blank picture.
find_program(RSVG_CONVERT rsvg-convert)
if(RSVG_CONVERT)
  add_test(NAME cli_svg_outputs_render
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/svg_outputs.sh $<TARGET_FILE:gerotor> ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(cli_svg_outputs_render PROPERTIES LABELS cli TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "[78] SVG files rendered")
endif()

# The compiled example of library use (examples/library_use.cpp) prints the same numbers as
# `gerotor analyze --json` for the same design: checked key by key by a second program.
add_executable(library_example_check library_example_check.cpp)
target_link_libraries(library_example_check PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(library_example_check PRIVATE ${GEROTOR_WARNINGS})
add_test(NAME library_example_matches_cli
         COMMAND sh -c "\"$0\" \"$3\" > \"$4.txt\" && \"$1\" analyze \"$3\" --json > \"$4.json\" && \"$2\" \"$4.txt\" \"$4.json\""
                 $<TARGET_FILE:gerotor_library_use> $<TARGET_FILE:gerotor> $<TARGET_FILE:library_example_check>
                 ${PROJECT_SOURCE_DIR}/examples/automotive-lube-pump.json ${CMAKE_CURRENT_BINARY_DIR}/library-example)
set_tests_properties(library_example_matches_cli PROPERTIES LABELS cli)
