# md3render — top-level build. One static library per module (loaders/*, renderer/*), one executable.
cmake_minimum_required(VERSION 3.25)
project(md3render VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MD3R_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MD3R_FUZZ "Build libFuzzer targets (requires clang)" OFF)
option(MD3R_BUILD_TESTS "Build unit/render tests" ON)
option(MD3R_BUILD_BENCH "Build benchmarks" ON)

include(cmake/Dependencies.cmake)
include(cmake/Module.cmake)

add_compile_options(-Wall -Wextra)
if(MD3R_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 reports -Wmaybe-uninitialized false positives inside libstdc++ (std::regex) under ASan.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

# Modules: every folder under loaders/ and renderer/ with a CMakeLists.txt is a module.
foreach(group loaders renderer)
  file(GLOB _mods LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${group}/*)
  list(SORT _mods)
  foreach(m ${_mods})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
      add_subdirectory(${m})
    endif()
  endforeach()
endforeach()

if(MD3R_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
