# gerotor_core: plain C++20 — parameters, validation, profiles, kinematics, chambers, analysis, files.
add_library(gerotor_core
  src/geometric_analysis.cpp
  src/analysis_cost.cpp
  src/chamber_dynamics.cpp
  src/fluid.cpp
  src/clearance_map.cpp
  src/comparison_model.cpp
  src/contact.cpp
  src/contact_io.cpp
  src/data_import.cpp
  src/dynamics_io.cpp
  src/design_io.cpp
  src/file_io.cpp
  src/profile.cpp
  src/flow.cpp
  src/ports.cpp
  src/port_overlap.cpp
  src/part_set.cpp
  src/profile_svg.cpp
  src/analyze.cpp
  src/result.cpp
  src/reynolds.cpp
  src/face_film.cpp
  src/face_film_io.cpp
  src/journal_bearing.cpp
  src/svg_plot.cpp
  src/nsga2.cpp
  src/optimize.cpp
  src/parameters.cpp
  src/process.cpp
  src/units.cpp
  src/strict_json.cpp
  src/study.cpp
  src/study_files.cpp
  src/study_summary.cpp
  src/sweep.cpp
  src/result_list.cpp
  src/results_io.cpp
  src/rotor_pair.cpp
  src/text.cpp
  src/tolerance.cpp
  src/torque.cpp
  src/validation.cpp
)
target_include_directories(gerotor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(gerotor_core PRIVATE ${GEROTOR_WARNINGS})
target_compile_features(gerotor_core PUBLIC cxx_std_20)
target_link_libraries(gerotor_core PRIVATE nlohmann_json::nlohmann_json)

find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
target_link_libraries(gerotor_core PRIVATE PkgConfig::POLYCLIPPING)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(gerotor_core PRIVATE Eigen3::Eigen)
# SUNDIALS CVODE (BDF) for the chamber dynamics' stiff ODEs (shared/STACK.md).
find_package(SUNDIALS REQUIRED)
target_link_libraries(gerotor_core PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
find_package(Threads REQUIRED)
target_link_libraries(gerotor_core PUBLIC Threads::Threads)
