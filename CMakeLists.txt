cmake_minimum_required(VERSION 3.22)
project(mapray LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO's CMake config names a missing opencv include dir on Debian 12: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# Part files (renderer/parts/part_exr.cpp) and EXR images (renderer/core/exr_codec.cpp) are
# written with OpenEXR alone: its ten libraries load in milliseconds, where the image-file
# module's take a third of a second.
find_package(OpenEXR 3 REQUIRED CONFIG)

# OpenSubdiv's CMake config names a static libosdCPU.a that Debian does not ship: find the
# shared library and the headers instead.
find_library(MAPRAY_OSD_CPU_LIBRARY osdCPU REQUIRED)
find_path(MAPRAY_OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
add_library(mapray_opensubdiv UNKNOWN IMPORTED)
set_target_properties(mapray_opensubdiv PROPERTIES IMPORTED_LOCATION ${MAPRAY_OSD_CPU_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${MAPRAY_OSD_INCLUDE_DIR})

# OpenVDB ships only a find module, in its multiarch library folder (it also needs Boost's
# iostreams config). Its folder joins the module path for this one call, so that its FindTBB
# does not replace TBB's own config for anything else. Configuring prints a stray
# "COMPONENT = openvdb" and a note on Imath's missing Python library: both harmless.
find_path(MAPRAY_OPENVDB_MODULE_DIR FindOpenVDB.cmake PATHS ${CMAKE_SYSTEM_PREFIX_PATH}
          PATH_SUFFIXES lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB lib/cmake/OpenVDB
          NO_DEFAULT_PATH)
set(mapray_saved_module_path ${CMAKE_MODULE_PATH})
list(APPEND CMAKE_MODULE_PATH ${MAPRAY_OPENVDB_MODULE_DIR})
find_package(OpenVDB REQUIRED)
set(CMAKE_MODULE_PATH ${mapray_saved_module_path})

set(MAPRAY_WARNINGS -Wall -Wextra)
# `make test-asan`: every target of ours under AddressSanitizer and UndefinedBehaviorSanitizer
# (the Debian libraries are not instrumented, but ASan still sees their heap use); any report
# ends the process, so a test or the fuzzer fails. -O1 -g1 keeps the build and the suite fast
# enough to run in `make test`.
option(MAPRAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MAPRAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  # In every target made below, as an object of its own: an executable's operator new preempts
  # the sanitizer runtime's (one in a static library would not be pulled in).
  add_library(mapray_operator_new OBJECT renderer/sanitizer/operator_new.cpp)
  set_target_properties(mapray_operator_new PROPERTIES POSITION_INDEPENDENT_CODE ON)  # modules
  link_libraries(mapray_operator_new)
endif()
# sqrt and friends inline to one instruction when they need not set errno; nothing reads it.
add_compile_options(-fno-math-errno)

# The renderer library, the CLI and the tests compile eight files to a unit: most of a file's
# compile time is the headers and inline code it shares with the others (the scene types,
# toml++, JSON, CLI11, gtest), and `make test` builds everything twice. So no two files of one target may define the
# same name in their unnamed namespaces (shared helpers have a header; the tests' are in
# tests/test_util.h). -DMAPRAY_UNITY_BUILD=OFF rebuilds one edited file alone.
option(MAPRAY_UNITY_BUILD "Compile the renderer, the CLI and the tests eight files to a unit" ON)
function(mapray_unity_build target)
  if(MAPRAY_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# Our headers are included as "renderer/core/x.h", "textures/solid/x.h", "shadows/x.h". Every
# folder of renderer/ (and textures/, shadows/, each with its subfolders) is one library, made
# by mapray_folder_library: FOLDER's sources, linked to the folders it USES. A folder may
# include its own headers and those of the folders it uses, directly or through one another;
# the layering check (tools/check_layers.cmake, run before anything compiles) fails the build
# on any other include. docs/design.md draws the map.
function(mapray_folder_library name folder)
  cmake_parse_arguments(PARSE_ARGV 2 arg "UNITY" "" "USES")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${MAPRAY_WARNINGS})
  if(arg_UNITY)
    mapray_unity_build(${name})
  endif()
  foreach(used IN LISTS arg_USES)
    get_property(library GLOBAL PROPERTY "mapray_library_of:${used}")
    if(NOT library)
      message(FATAL_ERROR "${folder} uses ${used}, which has no library yet (declare it first)")
    endif()
    target_link_libraries(${name} PUBLIC ${library})
  endforeach()
  set_property(GLOBAL PROPERTY "mapray_library_of:${folder}" ${name})
  string(JOIN "," uses ${arg_USES})
  set_property(GLOBAL APPEND PROPERTY mapray_layers "${folder}=${uses}")
endfunction()

mapray_folder_library(mapray_core renderer/core)
target_link_libraries(mapray_core PUBLIC embree TBB::tbb glm::glm Threads::Threads ${CMAKE_DL_LIBS})
# PNG and EXR output in-process (png_codec.h, exr_codec.h)
target_link_libraries(mapray_core PRIVATE PNG::PNG OpenEXR::OpenEXR)

# OpenImageIO and the ~250 libraries it loads live in a module that mapray opens on its first
# image read or write (renderer/core/image_file_module.h), so a start that reads no image
# (`mapray --help`) does not relocate them. It sits beside every executable (the build folder).
add_library(mapray_image_io MODULE renderer/image_io/oiio_image_io.cpp)
target_include_directories(mapray_image_io PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(mapray_image_io PRIVATE ${MAPRAY_WARNINGS})
target_link_libraries(mapray_image_io PRIVATE PkgConfig::OIIO)
set_target_properties(mapray_image_io PROPERTIES PREFIX "lib" OUTPUT_NAME mapray_image_io
                      CXX_VISIBILITY_PRESET hidden)
set_property(GLOBAL APPEND PROPERTY mapray_layers "renderer/image_io=renderer/core")
add_dependencies(mapray_core mapray_image_io)
# Executables load only the libraries they call into.
add_link_options(-Wl,--as-needed)
# Only renderer/core/subdivision*.cpp and limit_surface.cpp include OpenSubdiv.
target_link_libraries(mapray_core PRIVATE mapray_opensubdiv)

# The texture and shadow techniques themselves, with no scene around them.
mapray_folder_library(mapray_textures textures USES renderer/core)
# OpenVDB lives in a module too (textures/solid/vdb_grid_impl.h): linked into the executable,
# its library cost every process 50 ms of symbol binding, for the one texture type that reads
# it. Only the module and two tests that write grids of their own (vdb_grid_test.cpp,
# fuzz/hostile_grids.cpp) include OpenVDB (its headers cost ~20 s per translation unit).
add_library(mapray_vdb MODULE renderer/vdb_io/openvdb_grid.cpp)
target_include_directories(mapray_vdb PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(mapray_vdb PRIVATE ${MAPRAY_WARNINGS})
target_link_libraries(mapray_vdb PRIVATE OpenVDB::openvdb glm::glm)
# Default visibility: OpenVDB's templates keep static members (type names, registries) that
# must be the library's own copies, not hidden ones of the module's.
set_target_properties(mapray_vdb PROPERTIES PREFIX "lib" OUTPUT_NAME mapray_vdb)
set_property(GLOBAL APPEND PROPERTY mapray_layers "renderer/vdb_io=textures")
add_dependencies(mapray_textures mapray_vdb)
mapray_folder_library(mapray_shadows shadows USES renderer/core)
# Its wide lookups must round as the scalar ones do: no fused multiply-adds where AVX-512 has
# them.
set_source_files_properties(${PROJECT_SOURCE_DIR}/shadows/shadow_map_wide.cpp PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off)

# The scene description and the tools its readers share; then the families' records, each
# reading and editing the description.
mapray_folder_library(mapray_scene renderer/scene UNITY USES textures shadows)
target_link_libraries(mapray_scene PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
mapray_folder_library(mapray_texture_types renderer/textures UNITY USES renderer/scene)
mapray_folder_library(mapray_shapes renderer/shapes UNITY USES renderer/scene)
target_link_libraries(mapray_shapes PRIVATE TinyGLTF::TinyGLTF)  # gltf_loader.cpp alone
mapray_folder_library(mapray_lights renderer/lights UNITY USES renderer/scene)
set_source_files_properties(${PROJECT_SOURCE_DIR}/renderer/lights/point_light_wide.cpp
                            ${PROJECT_SOURCE_DIR}/renderer/lights/rect_light_wide.cpp PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off SKIP_UNITY_BUILD_INCLUSION ON)
mapray_folder_library(mapray_materials renderer/materials UNITY USES renderer/textures)
# A built scene traced into a film; then a scene file loaded, budgeted, built and rendered.
mapray_folder_library(mapray_integrator renderer/integrator UNITY
                      USES renderer/lights renderer/materials)
# Its SIMD loops must round as the scalar code does: no fused multiply-adds in the clones for
# processors that have them (and such a file is never merged into a unity source).
set_source_files_properties(${PROJECT_SOURCE_DIR}/renderer/integrator/block_film.cpp PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off SKIP_UNITY_BUILD_INCLUSION ON)
mapray_folder_library(mapray_pipeline renderer/pipeline UNITY
                      USES renderer/integrator renderer/shapes)
# What is made of renders: parts of a split one, measurements, reports; Slurm jobs.
mapray_folder_library(mapray_parts renderer/parts UNITY USES renderer/pipeline)
target_link_libraries(mapray_parts PRIVATE OpenEXR::OpenEXR)  # part_exr.cpp
mapray_folder_library(mapray_analysis renderer/analysis UNITY USES renderer/pipeline)
mapray_folder_library(mapray_report renderer/report UNITY USES renderer/analysis)
mapray_folder_library(mapray_cluster renderer/cluster USES renderer/core)
# The commands, as the CLI runs them.
mapray_folder_library(mapray_commands renderer/commands UNITY
                      USES renderer/report renderer/parts renderer/cluster)
# Where `mapray sweep` finds tools/plot_sweep.py when run from the build tree.
target_compile_definitions(mapray_commands PRIVATE MAPRAY_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
# Everything but the CLI, for the tests, the fuzzer and the benchmarks.
add_library(mapray_renderer INTERFACE)
target_link_libraries(mapray_renderer INTERFACE mapray_commands)

file(GLOB cli_sources CONFIGURE_DEPENDS renderer/cli/*.cpp)
add_executable(mapray ${cli_sources})
mapray_unity_build(mapray)
target_compile_options(mapray PRIVATE ${MAPRAY_WARNINGS})
target_link_libraries(mapray PRIVATE mapray_renderer CLI11::CLI11)
# `mapray bench`'s default scene is the source tree's scenes/bench/cornell.toml, from any folder.
target_compile_definitions(mapray PRIVATE MAPRAY_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
set_property(GLOBAL APPEND PROPERTY mapray_layers "renderer/cli=renderer/commands")

# The layering check, before anything of ours compiles, again whenever a header or source
# changes.
get_property(mapray_layers GLOBAL PROPERTY mapray_layers)
string(JOIN "|" mapray_layers ${mapray_layers})
file(GLOB_RECURSE layered_files CONFIGURE_DEPENDS renderer/*.h renderer/*.cpp textures/*.h
     textures/*.cpp shadows/*.h shadows/*.cpp)
add_custom_command(OUTPUT layers.stamp
                   COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                           -DLAYERS=${mapray_layers} -DSTAMP=layers.stamp
                           -P ${PROJECT_SOURCE_DIR}/tools/check_layers.cmake
                   DEPENDS ${layered_files} ${PROJECT_SOURCE_DIR}/tools/check_layers.cmake
                   COMMENT "Checking that every folder includes only the folders it uses"
                   VERBATIM)
add_custom_target(mapray_layering DEPENDS layers.stamp)
add_dependencies(mapray_core mapray_layering)

# Tests: one gtest binary mirroring the tree, run by ctest, and their shared helpers.
enable_testing()
add_library(mapray_test_support STATIC tests/test_util.cpp tests/shadows/shadow_test_scene.cpp)
target_compile_options(mapray_test_support PRIVATE ${MAPRAY_WARNINGS})
target_link_libraries(mapray_test_support PUBLIC mapray_renderer GTest::gtest)
target_compile_definitions(mapray_test_support PUBLIC
                           MAPRAY_EXE="$<TARGET_FILE:mapray>"
                           MAPRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS tests/*_test.cpp)
# The tests that link a module's library themselves: image_test.cpp reads files back through
# OpenImageIO, the codec tests hold the in-process PNG and EXR codecs against its module, and
# vdb_grid_test.cpp writes grids with OpenVDB. They are a binary of their own, so that the
# other tests, each a process of its own, do not load OpenImageIO's ~250 libraries (0.3 s each)
# or bind OpenVDB's symbols (50 ms each).
set(library_tests ${PROJECT_SOURCE_DIR}/tests/renderer/core/image_test.cpp
                  ${PROJECT_SOURCE_DIR}/tests/renderer/core/png_codec_test.cpp
                  ${PROJECT_SOURCE_DIR}/tests/renderer/core/exr_codec_test.cpp
                  ${PROJECT_SOURCE_DIR}/tests/textures/solid/vdb_grid_test.cpp)
list(REMOVE_ITEM test_sources ${library_tests})
add_executable(mapray_tests ${test_sources})
target_compile_options(mapray_tests PRIVATE ${MAPRAY_WARNINGS})
mapray_unity_build(mapray_tests)
target_link_libraries(mapray_tests PRIVATE mapray_test_support GTest::gtest_main)
add_dependencies(mapray_tests mapray)
add_executable(mapray_image_tests ${library_tests})
target_compile_options(mapray_image_tests PRIVATE ${MAPRAY_WARNINGS})
target_link_libraries(mapray_image_tests PRIVATE mapray_test_support GTest::gtest_main
                      PkgConfig::OIIO PNG::PNG OpenEXR::OpenEXR OpenVDB::openvdb)
include(GoogleTest)
gtest_discover_tests(mapray_tests DISCOVERY_TIMEOUT 60)
gtest_discover_tests(mapray_image_tests DISCOVERY_TIMEOUT 60)

# The scene fuzzer (tests/fuzz/scene_fuzz.cpp): a bounded run is part of the suite, a long
# one is `make fuzz`.
file(GLOB fuzz_sources CONFIGURE_DEPENDS tests/fuzz/*.cpp)
add_executable(mapray_fuzz ${fuzz_sources})
target_compile_options(mapray_fuzz PRIVATE ${MAPRAY_WARNINGS})
target_link_libraries(mapray_fuzz PRIVATE mapray_renderer OpenVDB::openvdb)
set(MAPRAY_FUZZ_SECONDS 20 CACHE STRING "How long the suite's fuzz run lasts")
# A sweep and a tiled render through a local Slurm (tools/slurm-local.sh), against one process,
# and the faults a cluster has; skipped (exit 77) only where the daemons cannot start.
add_executable(mapray_kill_writer tests/cluster/kill_writer.cpp)
target_compile_options(mapray_kill_writer PRIVATE ${MAPRAY_WARNINGS})
add_test(NAME cluster.slurm
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cluster/slurm_test.sh $<TARGET_FILE:mapray>
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mapray_kill_writer>)
set_tests_properties(cluster.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

add_test(NAME fuzz.scenes
         COMMAND mapray_fuzz --corpus ${PROJECT_SOURCE_DIR}/scenes --seconds ${MAPRAY_FUZZ_SECONDS}
                 --seed 1 --findings ${PROJECT_BINARY_DIR}/fuzz-findings)
set_tests_properties(fuzz.scenes PROPERTIES TIMEOUT 600)

# Texture lookups against OpenImageIO's TextureSystem, run by hand: make bench-textures. Not
# built by default (nor the microbenchmarks below): `make test` does not need them.
add_executable(mapray_texture_peers EXCLUDE_FROM_ALL tests/peers/oiio_texture_compare.cpp)
target_compile_options(mapray_texture_peers PRIVATE ${MAPRAY_WARNINGS})
target_link_libraries(mapray_texture_peers PRIVATE mapray_renderer PkgConfig::OIIO)
target_compile_definitions(mapray_texture_peers PRIVATE MAPRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Microbenchmarks (Google Benchmark), run by hand: make microbench
file(GLOB bench_sources CONFIGURE_DEPENDS tests/bench/*.cpp)
if(bench_sources)
  add_executable(mapray_microbench EXCLUDE_FROM_ALL ${bench_sources})
  target_link_libraries(mapray_microbench PRIVATE mapray_renderer benchmark::benchmark)
endif()
