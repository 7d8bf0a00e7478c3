# gerotor_cad: OpenCASCADE solids and exports built from the core's geometry (no Qt).
find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization
             ApplicationFramework DataExchange)
add_library(gerotor_cad STATIC src/part_set.cpp src/rotor_solids.cpp)
target_include_directories(gerotor_cad PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(gerotor_cad SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(gerotor_cad PUBLIC gerotor_core TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo TKBRep TKTopAlgo
                      TKPrim TKMesh TKBO TKShHealing TKSTEP TKIGES TKXSBase TKSTL)
target_compile_options(gerotor_cad PRIVATE ${GEROTOR_WARNINGS})
