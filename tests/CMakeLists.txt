# Tests: one GoogleTest executable per module prefix of tests/unit/<module>_<topic>_test.cpp
# (and tests/render/*_test.cpp as "render"), linked against tests/support and the modules: loader
# groups (the parsers of untrusted input) against the loader modules only, so a sanitizer build of
# just those (target `loader_tests`) stays small; every other group against all modules.
find_package(GTest REQUIRED)
include(GoogleTest)
get_property(MD3R_ALL_MODULES GLOBAL PROPERTY MD3R_MODULES)

file(GLOB _support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(md3r_test_support STATIC ${_support})
target_include_directories(md3r_test_support PUBLIC ${PROJECT_SOURCE_DIR})
set(MD3R_LOADER_MODULES "")
foreach(m ${MD3R_ALL_MODULES})
  get_target_property(_dir ${m} SOURCE_DIR)
  if(_dir MATCHES "/loaders/")
    list(APPEND MD3R_LOADER_MODULES ${m})
  endif()
endforeach()
# Keep in step with the label regex of scripts/test.sh's sanitizer run.
set(MD3R_LOADER_GROUPS base vfs md3 q3 scene image gltf hostile)
target_link_libraries(md3r_test_support PUBLIC ${MD3R_LOADER_MODULES} GTest::gtest)
target_compile_definitions(md3r_test_support PUBLIC
  MD3R_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MD3R_BINARY_DIR="${PROJECT_BINARY_DIR}")

file(GLOB _unit CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
file(GLOB _render CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
set(_groups "")
foreach(src ${_unit})
  get_filename_component(n ${src} NAME_WE)
  string(REGEX MATCH "^[a-z0-9]+" g ${n})
  list(APPEND _src_${g} ${src})
  list(APPEND _groups ${g})
endforeach()
foreach(src ${_render})
  list(APPEND _src_render ${src})
  list(APPEND _groups render)
endforeach()
list(REMOVE_DUPLICATES _groups)

add_custom_target(loader_tests)
foreach(g ${_groups})
  add_executable(test_${g} ${_src_${g}})
  target_link_libraries(test_${g} PRIVATE md3r_test_support GTest::gtest_main)
  if(g IN_LIST MD3R_LOADER_GROUPS)
    add_dependencies(loader_tests test_${g})
  else()
    target_link_libraries(test_${g} PRIVATE ${MD3R_ALL_MODULES})
  endif()
  gtest_discover_tests(test_${g} DISCOVERY_TIMEOUT 120 TEST_PREFIX "${g}."
    PROPERTIES TIMEOUT 900 LABELS ${g})
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt AND MD3R_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay.cmake)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt AND MD3R_FUZZ)
  add_subdirectory(fuzz)
endif()

# Tests that run the md3render executable need it built first.
if(TARGET test_cli)
  add_dependencies(test_cli md3render)
  target_compile_definitions(test_cli PRIVATE MD3R_EXE="$<TARGET_FILE:md3render>")
endif()

# The batch report in headless Chromium (skipped, exit 77, when chromium is not installed).
if(TARGET md3render)
  add_test(NAME report.browser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:md3render>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report)
  set_tests_properties(report.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS report)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/farm/CMakeLists.txt)
  add_subdirectory(farm)
endif()

# scripts/setup.sh's install branch with fake apt-get/sudo/id/dpkg-query, as root and as a user.
add_test(NAME scripts.setup COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/setup_test.sh ${PROJECT_SOURCE_DIR}
                                    ${CMAKE_CURRENT_BINARY_DIR}/scripts/setup)
set_tests_properties(scripts.setup PROPERTIES LABELS scripts TIMEOUT 60)

# docs/limits.md must name only tests that exist.
add_test(NAME docs.limits_tests_exist COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/limits_tests_exist.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.limits_tests_exist PROPERTIES LABELS docs TIMEOUT 60)
# docs/material.md must name only tests that exist.
add_test(NAME docs.material_tests_exist COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/material_tests_exist.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.material_tests_exist PROPERTIES LABELS docs TIMEOUT 60)

# Python checks of the documents against the code (standard library only; python3 is in
# scripts/packages.txt).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Every code comment that cites the MD3 format reference names a section heading that exists there.
add_test(NAME docs.md3_format_citations
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/md3_format_citations.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.md3_format_citations PROPERTIES LABELS docs TIMEOUT 60)
# Every #include of another module is a direct DEPS of the including module and every DEPS is
# included; third-party headers only in the modules that declare them; the layering rules hold.
add_test(NAME docs.include_graph
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/include_graph.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.include_graph PROPERTIES LABELS docs TIMEOUT 60)
# docs/architecture.md's module table lists exactly the module folders, with their CMake DEPS and
# included third-party libraries, and its library table gives each library's true homes.
add_test(NAME docs.architecture_doc
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/architecture_doc.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.architecture_doc PROPERTIES LABELS docs TIMEOUT 60)
