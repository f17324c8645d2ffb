# tests/fuzz: libFuzzer targets for every surface that reads untrusted bytes: the reader, the
# evaluator and each mesh loader. Configure a separate build with clang:
#   CXX=clang++ CC=clang cmake -S . -B build-fuzz -G Ninja -DGMLRUN_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
# and run them with tests/fuzz/run.sh SECONDS.
#
# The interpreter and kernel sources are compiled a second time here, into gmlcore_fuzz and
# gmlkernel_fuzz, with coverage instrumentation and ASan+UBSan, so the parent's gmlcore and
# gmlkernel keep their own flags. When nlohmann/json.hpp is installed (nlohmann-json3-dev),
# tinygltf's implementation is compiled here too, instrumented, instead of linking Debian's
# uninstrumented libtinygltf.so: the glTF targets then see coverage inside the JSON parser.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GMLRUN_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
endif()

# GMLRUN_FUZZ_SANITIZE=OFF builds the targets with coverage and the assertions only, for long
# campaigns: the mesh loaders then run 3-6x more inputs per second. Every input such a campaign
# keeps is then replayed under the ASan+UBSan build (tests/fuzz/campaign.sh does both).
option(GMLRUN_FUZZ_SANITIZE "Build the fuzz targets with ASan and UBSan" ON)
if(GMLRUN_FUZZ_SANITIZE)
  set(GMLFUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
else()
  set(GMLFUZZ_SAN)
endif()
set(GMLFUZZ_LIB_FLAGS -fsanitize=fuzzer-no-link ${GMLFUZZ_SAN})
# Checks that are free to have while fuzzing: libstdc++'s bounds assertions, and the interpreter's
# check that every operator leaves the number of results its registry entry declares.
set(GMLFUZZ_DEFS _GLIBCXX_ASSERTIONS GML_CHECK_EFFECTS)

# The parent defines KERNEL_SOURCES and CORE_SOURCES; glob again if it ever stops doing so.
if(NOT KERNEL_SOURCES)
  file(GLOB KERNEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ops/kernel/*.cpp ${PROJECT_SOURCE_DIR}/ops/system/*.cpp)
endif()
if(NOT CORE_SOURCES)
  file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/interpreter/*.cpp ${PROJECT_SOURCE_DIR}/ops/*.cpp)
  list(REMOVE_ITEM CORE_SOURCES ${PROJECT_SOURCE_DIR}/interpreter/main.cpp)
endif()

find_path(GMLFUZZ_NLOHMANN_INCLUDE nlohmann/json.hpp)
if(GMLFUZZ_NLOHMANN_INCLUDE)
  message(STATUS "fuzz: compiling tinygltf with instrumentation (nlohmann/json.hpp found)")
  add_library(tinygltf_fuzz STATIC ${CMAKE_CURRENT_SOURCE_DIR}/tinygltf_impl.cpp)
  target_include_directories(tinygltf_fuzz SYSTEM PUBLIC ${GMLFUZZ_NLOHMANN_INCLUDE})
  target_compile_options(tinygltf_fuzz PRIVATE ${GMLFUZZ_LIB_FLAGS} -w)
  target_compile_definitions(tinygltf_fuzz PRIVATE ${GMLFUZZ_DEFS})
  set(GMLFUZZ_GLTF tinygltf_fuzz)
else()
  message(STATUS "fuzz: linking Debian's libtinygltf (install nlohmann-json3-dev for coverage inside it)")
  set(GMLFUZZ_GLTF TinyGLTF::TinyGLTF)
endif()

add_library(gmlkernel_fuzz STATIC ${KERNEL_SOURCES})
target_include_directories(gmlkernel_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/ops/kernel ${PROJECT_SOURCE_DIR}/ops/system)
target_link_libraries(gmlkernel_fuzz PUBLIC embree OpenMeshCore ${GMLFUZZ_GLTF} PNG::PNG ${LIB3MF_LIBRARY} Threads::Threads ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json)
target_link_libraries(gmlkernel_fuzz PRIVATE TBB::tbb)  # parallel.cpp, as gmlkernel
target_include_directories(gmlkernel_fuzz SYSTEM PRIVATE ${LIB3MF_INCLUDE_DIRS})
target_compile_options(gmlkernel_fuzz PRIVATE ${GMLFUZZ_LIB_FLAGS})
target_compile_definitions(gmlkernel_fuzz PUBLIC _USE_MATH_DEFINES ${GMLFUZZ_DEFS})

add_library(gmlcore_fuzz STATIC ${CORE_SOURCES})
target_include_directories(gmlcore_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/interpreter ${PROJECT_SOURCE_DIR}/ops)
target_link_libraries(gmlcore_fuzz PUBLIC gmlkernel_fuzz PkgConfig::READLINE nlohmann_json::nlohmann_json)
target_compile_options(gmlcore_fuzz PRIVATE ${GMLFUZZ_LIB_FLAGS})
target_compile_definitions(gmlcore_fuzz PUBLIC GMLRUN_VERSION="${PROJECT_VERSION}" ${GMLFUZZ_DEFS})

function(gml_fuzz_target name src lib)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${lib})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${GMLFUZZ_SAN} -Wall -Wextra)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${GMLFUZZ_SAN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  list(APPEND GMLFUZZ_ALL ${name})
  set(GMLFUZZ_ALL ${GMLFUZZ_ALL} PARENT_SCOPE)
endfunction()

gml_fuzz_target(fuzz_reader fuzz_reader.cpp gmlcore_fuzz)
gml_fuzz_target(fuzz_eval fuzz_eval.cpp gmlcore_fuzz)
# One loader target per format: the same source, told its file extension.
foreach(fmt stl obj ply off gltf glb)
  gml_fuzz_target(fuzz_${fmt} fuzz_mesh.cpp gmlkernel_fuzz)
  target_compile_definitions(fuzz_${fmt} PRIVATE GMLFUZZ_EXT=".${fmt}")
endforeach()

# solidify on graphs decoded from the bytes, checked by the property tests' mesh checks.
gml_fuzz_target(fuzz_solidify fuzz_solidify.cpp gmlkernel_fuzz)
target_sources(fuzz_solidify PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/solid_check.cpp ${PROJECT_SOURCE_DIR}/tests/unit/exact.cpp)
target_include_directories(fuzz_solidify PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_compile_definitions(fuzz_solidify PRIVATE GML_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(fuzz DEPENDS ${GMLFUZZ_ALL})
